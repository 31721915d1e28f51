#include "mc/random_stream.h"

#include <Random123/philox.h>

#include <cmath>

namespace chutesim::mc {

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV offset basis
  for (const char c : text) {
    h ^= static_cast<std::uint64_t>(static_cast<unsigned char>(c));
    h *= 1099511628211ull;  // FNV prime
  }
  return h;
}

double portableLog(double x) {
  // x = m 2^e with m in [sqrt(1/2), sqrt(2)); log m = 2 atanh(f), f = (m - 1) / (m + 1), |f| < 0.1716,
  // by its series 2 f (1 + f^2/3 + f^4/5 + ...): 13 terms leave f^26 / 27 < 1e-21 relative.
  int e = 0;
  double m = std::frexp(x, &e);  // exact: m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    e -= 1;
  }
  const double f = (m - 1.0) / (m + 1.0);
  const double f2 = f * f;
  double p = 1.0 / 25.0;
  for (int k = 11; k >= 0; --k) p = p * f2 + 1.0 / (2.0 * k + 1.0);
  // ln 2 split so that e * kLn2Hi is exact (kLn2Hi has its low 21 bits zero, |e| < 2^11).
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (2.0 * f * p + de * kLn2Lo);
}

KeyedStream::KeyedStream(std::uint64_t seed, std::uint64_t case_index, std::string_view path)
    : m_key{seed, fnv1a64(path)}, m_case(case_index) {}

std::uint64_t KeyedStream::bits() {
  const std::uint64_t word = m_draw % 4;
  if (word == 0) {
    const r123::Philox4x64 philox;
    const r123::Philox4x64::ctr_type ctr = {{m_case, m_draw / 4, 0, 0}};
    const r123::Philox4x64::key_type key = {{m_key[0], m_key[1]}};
    const r123::Philox4x64::ctr_type out = philox(ctr, key);
    for (std::size_t i = 0; i < 4; ++i) m_block[i] = out.v[i];
  }
  ++m_draw;
  return m_block[word];
}

double KeyedStream::uniform() {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(bits() >> 11) * kTwoToMinus53;
}

double KeyedStream::normal() {
  if (m_has_spare) {
    m_has_spare = false;
    return m_spare;
  }
  for (int attempt = 0; attempt < 1000; ++attempt) {
    // u, v uniform on [-1, 1); s = 0 is rejected, and s >= 2^-104 otherwise (multiples of 2^-52).
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double s = u * u + v * v;
    if (s >= 1.0 || s == 0.0) continue;
    const double scale = std::sqrt(-2.0 * portableLog(s) / s);
    m_spare = v * scale;
    m_has_spare = true;
    return u * scale;
  }
  return 0.0;
}

}  // namespace chutesim::mc
