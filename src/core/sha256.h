#pragma once
// SHA-256 (NIST FIPS 180-4, section 6.2), for the content digest that identifies a campaign: the
// resolved scene and every file it reads (issue 13). Written from the standard, checked against its
// published test vectors (tests/core/sha256_test.cpp).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace chutesim {

class Sha256 {
 public:
  Sha256();
  Sha256& update(std::string_view bytes);
  // The digest as 64 lower-case hex digits; the object is finished after it.
  std::string hex();

 private:
  void compress(const unsigned char* block);  // one 512-bit block, FIPS 180-4 eq. 6.2.2

  std::array<std::uint32_t, 8> m_h;
  unsigned char m_block[64];
  std::size_t m_fill = 0;          // bytes in m_block
  std::uint64_t m_length = 0;      // message bytes so far
};

// The digest of `bytes` in one call.
std::string sha256Hex(std::string_view bytes);

}  // namespace chutesim
