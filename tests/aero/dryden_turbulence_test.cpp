// Dryden turbulence: determinism, intensity, and the autocorrelations of MIL-F-8785C 3.7.2.
#include "aero/dryden_turbulence.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace chutesim;

namespace {

TurbulenceSpec sigmaSpec(double sigma_mps, double length_m) {
  TurbulenceSpec spec;
  spec.intensity = TurbulenceIntensity::kModerate;
  spec.sigma_mps = sigma_mps;
  spec.length_scale_m = length_m;
  return spec;
}

// Sample autocorrelation at an integer lag, mean removed.
double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double c0 = 0.0;
  double ck = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    c0 += (x[i] - mean) * (x[i] - mean);
    if (i + lag < x.size()) ck += (x[i] - mean) * (x[i + lag] - mean);
  }
  return ck / c0;
}

double sampleStd(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

// Bartlett's large-sample variance of the sample autocorrelation r_k of a stationary Gaussian series
// of n samples with true autocorrelation rho (Box, Jenkins and Reinsel, Time Series Analysis, eq. 2.1.13):
//   var r_k ~ (1/n) sum_j (rho_j^2 + rho_{j+k} rho_{j-k} - 4 rho_k rho_j rho_{j-k} + 2 rho_j^2 rho_k^2).
template <class Rho>
double bartlettStd(Rho rho, std::size_t k, std::size_t n, long terms) {
  const double rk = rho(static_cast<long>(k));
  double sum = 0.0;
  for (long j = -terms; j <= terms; ++j) {
    const long kk = static_cast<long>(k);
    sum += rho(j) * rho(j) + rho(j + kk) * rho(j - kk) - 4.0 * rk * rho(j) * rho(j - kk) +
           2.0 * rho(j) * rho(j) * rk * rk;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace

TEST_CASE("dryden: same seed gives the same gusts bit for bit, another seed other gusts") {
  const TurbulenceSpec spec = sigmaSpec(3.0, 533.4);
  DrydenTurbulence a(spec, 12345);
  DrydenTurbulence b(spec, 12345);
  DrydenTurbulence c(spec, 12346);
  bool anyDifferent = false;
  for (int i = 0; i < 2000; ++i) {
    // Varying dt and airspeed exercise both the series and closed-form branches.
    const double dt = (i % 7 == 0) ? 20.0 : 0.025;
    const double v = 40.0 + 0.01 * i;
    const Vec3 ga = a.step(dt, v);
    const Vec3 gb = b.step(dt, v);
    const Vec3 gc = c.step(dt, v);
    CHECK(std::memcmp(ga.data(), gb.data(), sizeof(double) * 3) == 0);
    if (ga != gc) anyDifferent = true;
  }
  CHECK(anyDifferent);
  CHECK(std::memcmp(a.current().data(), b.current().data(), sizeof(double) * 3) == 0);
}

TEST_CASE("dryden: intensity table and sigma override") {
  TurbulenceSpec spec;
  spec.intensity = TurbulenceIntensity::kLight;
  CHECK(DrydenTurbulence(spec, 1).sigma_mps() == 1.5);
  spec.intensity = TurbulenceIntensity::kModerate;
  CHECK(DrydenTurbulence(spec, 1).sigma_mps() == 3.0);
  spec.intensity = TurbulenceIntensity::kSevere;
  CHECK(DrydenTurbulence(spec, 1).sigma_mps() == 6.0);
  spec.sigma_mps = 2.25;
  CHECK(DrydenTurbulence(spec, 1).sigma_mps() == 2.25);
  spec.intensity = TurbulenceIntensity::kNone;
  CHECK(DrydenTurbulence(spec, 1).sigma_mps() == 2.25);
}

TEST_CASE("dryden: intensity none is exactly zero forever") {
  TurbulenceSpec spec;  // kNone, sigma_mps = -1
  DrydenTurbulence t(spec, 99);
  CHECK(t.sigma_mps() == 0.0);
  CHECK(t.current() == Vec3::Zero());
  for (int i = 0; i < 1000; ++i) CHECK(t.step(0.05, 60.0) == Vec3::Zero());
  spec.sigma_mps = 0.0;
  spec.intensity = TurbulenceIntensity::kNone;
  DrydenTurbulence z(spec, 99);
  CHECK(z.step(0.05, 60.0) == Vec3::Zero());
}

// One long run at L/V = 10 s with dt = 0.5 s (a dt V / L = 0.05: the series branch) and one with
// dt = 10 s (a dt V / L = 1: the closed-form branch). N = T / (L/V) = 20000 correlation times.
// Sample std: for a Gauss-Markov process the relative standard error of s is about 1/sqrt(2 N)
// (var s^2 ~ (2/T) int R^2 dtau = 2 sigma^4 (L/V) / T); the lateral R^2 integrates to less.
// 1/sqrt(40000) = 0.005; 4 standard errors: 2 %.
TEST_CASE("dryden: sample standard deviation of every component matches sigma") {
  const double sigma = 3.0;
  const double length = 533.4;
  const double airspeed = 53.34;  // L/V = 10 s
  const double corrTime = length / airspeed;
  const double nCorr = 20000.0;
  for (double dt : {0.5, 10.0}) {
    CAPTURE(dt);
    DrydenTurbulence t(sigmaSpec(sigma, length), 2024);
    const auto n = static_cast<std::size_t>(nCorr * corrTime / dt);
    std::vector<double> gx(n), gy(n), gz(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 g = t.step(dt, airspeed);
      gx[i] = g.x();
      gy[i] = g.y();
      gz[i] = g.z();
    }
    const double tol = 4.0 / std::sqrt(2.0 * nCorr);
    CHECK(std::abs(sampleStd(gx) / sigma - 1.0) <= tol);
    CHECK(std::abs(sampleStd(gy) / sigma - 1.0) <= tol);
    CHECK(std::abs(sampleStd(gz) / sigma - 1.0) <= tol);
  }
}

TEST_CASE("dryden: autocorrelation at lag L/V is exp(-1) vertical and exp(-1)/2 lateral") {
  // MIL-F-8785C: R_u(xi) = sigma^2 e^(-xi/L) (first order, here vertical);
  // R_v(xi) = sigma^2 (1 - xi/(2L)) e^(-xi/L) (second order, lateral). At xi = L: e^-1, e^-1 / 2.
  const double length = 533.4;
  const double airspeed = 53.34;  // L/V = 10 s
  const double dt = 0.5;
  const std::size_t lag = 20;    // 20 * 0.5 s = L/V
  const std::size_t n = 400000;  // 2e5 s = 20000 correlation times
  DrydenTurbulence t(sigmaSpec(1.0, length), 777);
  std::vector<double> gx(n), gy(n), gz(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 g = t.step(dt, airspeed);
    gx[i] = g.x();
    gy[i] = g.y();
    gz[i] = g.z();
  }
  const double perStep = dt * airspeed / length;  // correlation times per sample
  auto rhoU = [&](long j) { return std::exp(-perStep * static_cast<double>(std::labs(j))); };
  auto rhoV = [&](long j) {
    const double xi = perStep * static_cast<double>(std::labs(j));
    return (1.0 - xi / 2.0) * std::exp(-xi);
  };
  // Statistical tolerance: 4 Bartlett standard errors (about 0.0055 and 0.0051 here), summed over
  // 40 correlation times where rho has decayed below 1e-16.
  const double tolU = 4.0 * bartlettStd(rhoU, lag, n, 800);
  const double tolV = 4.0 * bartlettStd(rhoV, lag, n, 800);
  CAPTURE(tolU);
  CAPTURE(tolV);
  CHECK(std::abs(autocorrelation(gz, lag) - std::exp(-1.0)) <= tolU);
  CHECK(std::abs(autocorrelation(gx, lag) - 0.5 * std::exp(-1.0)) <= tolV);
  CHECK(std::abs(autocorrelation(gy, lag) - 0.5 * std::exp(-1.0)) <= tolV);
  // The lateral filter's autocorrelation crosses zero at xi = 2L, where the first-order one is
  // still e^-2 = 0.135: a check that tells the two filters apart.
  CHECK(std::abs(autocorrelation(gx, 2 * lag)) <= 4.0 * bartlettStd(rhoV, 2 * lag, n, 800));
}
