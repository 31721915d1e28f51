#include <doctest/doctest.h>

#include <Random123/philox.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "mc/random_stream.h"

using chutesim::mc::KeyedStream;

namespace {

// Sample moments of n draws.
struct Moments {
  double mean = 0, variance = 0, kurtosis = 0;  // kurtosis: m4 / m2^2 (3 for a normal)
};

template <class Draw>
Moments momentsOf(int n, Draw&& draw) {
  std::vector<double> x(static_cast<std::size_t>(n));
  double sum = 0;
  for (auto& v : x) sum += (v = draw());
  Moments m;
  m.mean = sum / n;
  double m2 = 0, m4 = 0;
  for (double v : x) {
    const double d = v - m.mean;
    m2 += d * d;
    m4 += d * d * d * d;
  }
  m2 /= n;
  m4 /= n;
  m.variance = m2;
  m.kurtosis = m4 / (m2 * m2);
  return m;
}

}  // namespace

TEST_CASE("random stream: FNV-1a 64 of known strings") {
  // The published test values of FNV-1a 64 (offset basis for "", and "a").
  CHECK(chutesim::mc::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(chutesim::mc::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(chutesim::mc::fnv1a64("foobar") == 0x85944171f73967e8ull);
}

TEST_CASE("random stream: the same (seed, case, path) gives bit-identical draws") {
  KeyedStream a(42, 7, "vehicle.mass"), b(42, 7, "vehicle.mass");
  for (int i = 0; i < 1000; ++i) {
    REQUIRE(a.bits() == b.bits());
    REQUIRE(a.uniform() == b.uniform());
    REQUIRE(a.normal() == b.normal());
  }
  // Pinned values: the first draws of this stream on any machine (Philox4x64-10 and the fixed
  // recipe of random_stream.h); a change here changes every recorded campaign.
  KeyedStream c(1, 0, "vehicle.mass");
  CHECK(c.bits() == 0x02d6ca641e6bd68aull);
  CHECK(c.uniform() == 0x1.c908c3da96411p-1);
  CHECK(c.normal() == -0x1.2ab82a79b8291p-1);
}

TEST_CASE("random stream: Philox4x64-10 gives the Random123 known-answer block for zero counter and key") {
  const r123::Philox4x64 philox;
  const r123::Philox4x64::ctr_type out = philox({{0, 0, 0, 0}}, {{0, 0}});
  CHECK(out.v[0] == 0x16554d9eca36314cull);
  CHECK(out.v[1] == 0xdb20fe9d672d0fdcull);
  CHECK(out.v[2] == 0xd7e772cee186176bull);
  CHECK(out.v[3] == 0x7e68b68aec7ba23bull);
}

TEST_CASE("random stream: seed, case and path each change the draws") {
  const std::uint64_t base = KeyedStream(1, 2, "p").bits();
  CHECK(KeyedStream(2, 2, "p").bits() != base);
  CHECK(KeyedStream(1, 3, "p").bits() != base);
  CHECK(KeyedStream(1, 2, "q").bits() != base);
  // Swapping seed and case index is another stream (they are key and counter, not mixed).
  CHECK(KeyedStream(2, 1, "p").bits() != base);
}

TEST_CASE("random stream: uniform draws lie in [0, 1) and have the uniform's mean and variance") {
  KeyedStream s(2024, 0, "test.uniform");
  constexpr int kN = 100000;
  double lo = 1, hi = 0;
  const Moments m = momentsOf(kN, [&] {
    const double u = s.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    return u;
  });
  CHECK(lo >= 0.0);
  CHECK(hi < 1.0);
  // Mean 1/2, sd of the mean sqrt(1/12 / n) = 9.1e-4: 5 sigma = 4.6e-3. Variance 1/12, sd of the
  // sample variance sqrt((1/80 - 1/144) / n) = 2.4e-4: 5 sigma = 1.2e-3.
  CHECK(std::abs(m.mean - 0.5) < 4.6e-3);
  CHECK(std::abs(m.variance - 1.0 / 12.0) < 1.2e-3);
}

TEST_CASE("random stream: normal draws have mean 0, variance 1 and kurtosis 3") {
  KeyedStream s(2024, 0, "test.normal");
  constexpr int kN = 100000;
  const Moments m = momentsOf(kN, [&] { return s.normal(); });
  // 5 sigma of each sample statistic for n = 1e5: mean sqrt(1/n) = 3.2e-3 -> 0.016; variance
  // sqrt(2/n) = 4.5e-3 -> 0.022; kurtosis sqrt(24/n) = 0.015 -> 0.077.
  CHECK(std::abs(m.mean) < 0.016);
  CHECK(std::abs(m.variance - 1.0) < 0.022);
  CHECK(std::abs(m.kurtosis - 3.0) < 0.077);
}

TEST_CASE("random stream: portableLog agrees with std::log to a few ulp") {
  for (double x : {1e-300, 2.0e-31, 1e-5, 0.1, 0.5, 0.7071, 0.70710678118654752, 0.9999999, 1.0, 1.0000001, 1.5,
                   2.0, 10.0, 12345.678, 1e300}) {
    const double expected = std::log(x);
    CHECK(std::abs(chutesim::mc::portableLog(x) - expected) <= 4e-16 * std::max(1.0, std::abs(expected)));
  }
  CHECK(chutesim::mc::portableLog(1.0) == 0.0);
}
