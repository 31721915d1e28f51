#pragma once
// Keyed, counter-based random numbers for Monte Carlo dispersions (DESIGN.md convention 7). A stream
// is a pure function of (seed, case index, parameter path, draw number), so a case's draws do not
// depend on which other cases or parameters exist, the order cases run in, threads or shards:
//   key     = (seed, FNV-1a 64 of the path)     two 64-bit key words
//   counter = (case index, draw block, 0, 0)   four 64-bit counter words
//   block   = Philox4x64-10(counter, key)      four 64-bit outputs, used in order
// Philox4x64 rather than Philox2x64: the latter's key is one 64-bit word, which cannot hold the seed
// and the path hash apart, and mixing them into one word would let (seed, path) pairs collide.
// Only integer arithmetic and IEEE-exact double operations (+ - * / sqrt, frexp) are used, never
// the C library's log or trigonometry, whose last bit may differ between libm builds and CPUs.
#include <array>
#include <cstdint>
#include <string_view>

namespace chutesim::mc {

// FNV-1a, 64 bits, of the bytes of `text`.
std::uint64_t fnv1a64(std::string_view text);

// Natural logarithm of a positive, finite, normal double from IEEE-exact operations only (within a
// few ulp of the true value; identical bits on every machine).
double portableLog(double x);

class KeyedStream {
 public:
  KeyedStream(std::uint64_t seed, std::uint64_t case_index, std::string_view path);

  // The next 64 random bits.
  std::uint64_t bits();
  // Uniform on [0, 1): the top 53 bits of one draw, times 2^-53.
  double uniform();
  // Standard normal by Marsaglia's polar method on uniform() (pairs; the second is kept for the
  // next call). Bounded at 1000 rejections, after which 0 is returned: with acceptance pi/4 per
  // try that has probability (1 - pi/4)^1000 < 1e-660.
  double normal();

  // Number of 64-bit draws taken so far.
  std::uint64_t drawCount() const { return m_draw; }

 private:
  std::array<std::uint64_t, 2> m_key;
  std::uint64_t m_case;
  std::uint64_t m_draw = 0;             // index of the next 64-bit draw
  std::array<std::uint64_t, 4> m_block{};  // outputs of block m_draw / 4 once computed
  bool m_has_spare = false;
  double m_spare = 0.0;
};

}  // namespace chutesim::mc
