// SHA-256 against the test vectors published with NIST FIPS 180-4 (csrc.nist.gov examples "SHA256.pdf"
// and "SHA2_Additional"): one block, two blocks, and a million bytes fed in pieces that do not
// line up with the 64-byte blocks.
#include <doctest/doctest.h>

#include <string>

#include "core/sha256.h"

using chutesim::Sha256;
using chutesim::sha256Hex;

TEST_CASE("sha256: the published one-block and two-block examples") {
  CHECK(sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_CASE("sha256: a million 'a' in uneven pieces") {
  Sha256 h;
  const std::string piece(999, 'a');
  long fed = 0;
  while (fed + 999 <= 1000000) {
    h.update(piece);
    fed += 999;
  }
  h.update(std::string(static_cast<size_t>(1000000 - fed), 'a'));
  CHECK(h.hex() == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("sha256: messages at the padding boundary (55, 56 and 64 bytes) differ and are stable") {
  // 55 bytes pad into one block, 56 need a second: both paths of hex(). Expected values from an
  // independent implementation (Python hashlib.sha256).
  const std::string a55(55, 'a'), a56(56, 'a'), a64(64, 'a');
  CHECK(sha256Hex(a55) == "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  CHECK(sha256Hex(a56) == "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  CHECK(sha256Hex(a64) == "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}
