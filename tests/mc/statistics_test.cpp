// Campaign statistics against independent references. Every number below came from SciPy 1.10.1 /
// NumPy 1.24.2 (Debian bookworm python3-scipy), in a throwaway script, with the call named beside it.
// The beta and binomial values were also checked against mpmath 1.2.1 at 40 digits (the exact binomial
// sum, bisected for the quantiles): scipy.stats.beta (Boost) agrees with it to about 1e-15 relative.
// scipy.special.betainc (Cephes) is NOT used: it is off by up to 6e-10 relative at a = b = 1e5.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "mc/statistics.h"

using namespace chutesim::stats;

namespace {

// Relative tolerance policy of this file: 1e-9 (the brief's). Our values come from lgamma-based
// log prefactors, whose absolute error is about eps * |lgamma(a + b)|, i.e. ~5e-12 relative for
// n = 3000; 1e-9 leaves that a wide margin. The a, b = 1e4 .. 1e5 cases get 1e-8: lgamma(2e5) ~ 2.2e6,
// so the prefactor alone carries ~5e-10 relative round-off.
constexpr double kRel = 1e-9;
constexpr double kRelLargeShape = 1e-8;

bool nearRel(double value, double reference, double rel) {
  if (reference == 0.0) return value == 0.0;
  return std::abs(value - reference) <= rel * std::abs(reference);
}

#define CHECK_REL(value, reference, rel) \
  CHECK_MESSAGE(nearRel((value), (reference), (rel)), "value " << (value) << " reference " << (reference))

struct CpCase {
  long k, n;
  double lo, hi;
};

}  // namespace

TEST_CASE("statistics: Clopper-Pearson 95% intervals match scipy.stats.beta.ppf") {
  // lo = scipy.stats.beta.ppf(0.025, k, n - k + 1) (0 if k = 0),
  // hi = scipy.stats.beta.ppf(0.975, k + 1, n - k) (1 if k = n).
  const CpCase cases[] = {
      {17, 3000, 0.0033044037513013983, 0.009057427229270462},
      {11, 3000, 0.001831764284505793, 0.006551187276506007},
      {2, 3000, 8.074662552361534e-05, 0.0024061330938171446},
      {218, 3000, 0.06363117130055165, 0.08254574136565716},
      {0, 3000, 0.0, 0.0012288708038255115},
      {3000, 3000, 0.9987711291961745, 1.0},
      {5, 10, 0.18708602844739855, 0.8129139715526015},
  };
  for (const CpCase& c : cases) {
    CAPTURE(c.k);
    CAPTURE(c.n);
    const Interval ci = clopperPearson(c.k, c.n);
    CHECK_REL(ci.lo, c.lo, kRel);
    CHECK_REL(ci.hi, c.hi, kRel);
  }
  // k = 0 and k = n are exact by definition.
  CHECK(clopperPearson(0, 3000).lo == 0.0);
  CHECK(clopperPearson(3000, 3000).hi == 1.0);
  // k = 0: hi = 1 - (alpha/2)^(1/n) in closed form.
  CHECK_REL(clopperPearson(0, 3000).hi, -std::expm1(std::log(0.025) / 3000.0), kRel);
}

TEST_CASE("statistics: Clopper-Pearson at another confidence and on bad input") {
  // scipy.stats.beta.ppf(0.005, 17, 2984), scipy.stats.beta.ppf(0.995, 18, 2983)
  const Interval ci = clopperPearson(17, 3000, 0.99);
  CHECK_REL(ci.lo, 0.0027537723718811065, kRel);
  CHECK_REL(ci.hi, 0.010239944137482974, kRel);
  // Nothing known from no cases.
  CHECK(clopperPearson(0, 0).lo == 0.0);
  CHECK(clopperPearson(0, 0).hi == 1.0);
  CHECK(clopperPearson(3, -1).hi == 1.0);
  CHECK(std::isnan(clopperPearson(-1, 10).lo));
  CHECK(std::isnan(clopperPearson(11, 10).hi));
  CHECK(std::isnan(clopperPearson(5, 10, 1.0).lo));
  CHECK(std::isnan(clopperPearson(5, 10, 0.0).lo));
  CHECK(std::isnan(clopperPearson(5, 10, std::numeric_limits<double>::quiet_NaN()).lo));
}

TEST_CASE("statistics: Clopper-Pearson is symmetric, nested and covers k/n") {
  // lo(k, n) = 1 - hi(n - k, n): swapping failures and successes mirrors the interval.
  for (const long n : {1L, 2L, 7L, 10L, 100L, 3000L}) {
    for (long k = 0; k <= n; k += (n > 100 ? 97 : 1)) {
      CAPTURE(n);
      CAPTURE(k);
      const Interval ci = clopperPearson(k, n);
      const Interval mirror = clopperPearson(n - k, n);
      CHECK(std::abs(ci.lo - (1.0 - mirror.hi)) <= 1e-12);
      CHECK(std::abs(ci.hi - (1.0 - mirror.lo)) <= 1e-12);
      const double phat = static_cast<double>(k) / static_cast<double>(n);
      CHECK(ci.lo <= phat);
      CHECK(phat <= ci.hi);
      // A higher confidence gives a wider interval.
      const Interval wide = clopperPearson(k, n, 0.99);
      CHECK(wide.lo <= ci.lo);
      CHECK(ci.hi <= wide.hi);
    }
  }
}

TEST_CASE("statistics: regularized incomplete beta matches scipy.stats.beta.cdf") {
  struct IbCase {
    double a, b, x, ref, rel;
  };
  // ref = scipy.stats.beta.cdf(x, a, b)
  const IbCase cases[] = {
      {0.5, 0.5, 0.3, 0.36901011956554536, kRel},
      {2, 3, 0.4, 0.5247999999999999, kRel},
      {1, 1, 0.77, 0.77, kRel},
      {5, 10, 0.9, 0.99999993159585, kRel},
      {17, 2984, 0.005, 0.33563561020647076, kRel},
      {0.1, 7, 0.01, 0.7961237717987596, kRel},
      {300, 700, 0.31, 0.7564186827315511, kRel},
      {2, 3000, 1e-4, 0.036950759923847463, kRel},
      {1e4, 2e4, 0.335, 0.7301346342435704, kRelLargeShape},
      {1e5, 1e5, 0.499, 0.1855467445575576, kRelLargeShape},
  };
  for (const IbCase& c : cases) {
    CAPTURE(c.a);
    CAPTURE(c.b);
    CAPTURE(c.x);
    CHECK_REL(regularizedIncompleteBeta(c.a, c.b, c.x), c.ref, c.rel);
    // The symmetry I_x(a, b) = 1 - I_{1-x}(b, a), in absolute terms (one side is near 1); the large
    // shapes carry their lgamma round-off (3e-11 at a = b = 1e5).
    const double symmetry_tol = c.rel == kRelLargeShape ? 1e-10 : 1e-12;
    CHECK(std::abs(regularizedIncompleteBeta(c.b, c.a, 1.0 - c.x) - (1.0 - c.ref)) <= symmetry_tol);
  }
  CHECK(regularizedIncompleteBeta(3, 4, 0.0) == 0.0);
  CHECK(regularizedIncompleteBeta(3, 4, 1.0) == 1.0);
  CHECK(std::isnan(regularizedIncompleteBeta(0, 4, 0.5)));
  CHECK(std::isnan(regularizedIncompleteBeta(3, -1, 0.5)));
  CHECK(std::isnan(regularizedIncompleteBeta(3, 4, -0.1)));
  CHECK(std::isnan(regularizedIncompleteBeta(3, 4, 1.1)));
  CHECK(std::isnan(regularizedIncompleteBeta(3, 4, std::numeric_limits<double>::quiet_NaN())));
  CHECK(std::isnan(regularizedIncompleteBeta(std::numeric_limits<double>::infinity(), 4, 0.5)));
}

TEST_CASE("statistics: inverse incomplete beta inverts, and matches scipy.stats.beta.ppf") {
  // scipy.stats.beta.ppf(0.3, 2.5, 7.5), scipy.stats.beta.ppf(0.9, 0.5, 0.5)
  CHECK_REL(inverseRegularizedIncompleteBeta(2.5, 7.5, 0.3), 0.16694327320179275, kRel);
  CHECK_REL(inverseRegularizedIncompleteBeta(0.5, 0.5, 0.9), 0.9755282581475768, kRel);
  for (const double p : {1e-8, 0.025, 0.5, 0.975, 1.0 - 1e-8}) {
    CAPTURE(p);
    const double x = inverseRegularizedIncompleteBeta(40, 2960, p);
    CHECK_REL(regularizedIncompleteBeta(40, 2960, x), p, 1e-10);
  }
  CHECK(inverseRegularizedIncompleteBeta(3, 4, 0.0) == 0.0);
  CHECK(inverseRegularizedIncompleteBeta(3, 4, 1.0) == 1.0);
  CHECK(std::isnan(inverseRegularizedIncompleteBeta(3, 4, 1.5)));
  CHECK(std::isnan(inverseRegularizedIncompleteBeta(-3, 4, 0.5)));
  CHECK(std::isnan(inverseRegularizedIncompleteBeta(3, 4, std::numeric_limits<double>::quiet_NaN())));
}

TEST_CASE("statistics: binomial cdf matches scipy.stats.binom.cdf") {
  struct BcCase {
    long k, n;
    double p, ref;
  };
  // ref = scipy.stats.binom.cdf(k, n, p)
  const BcCase cases[] = {
      {3, 10, 0.3, 0.6496107184000002},      {0, 20, 0.1, 0.12157665459056925},
      {17, 3000, 0.005, 0.7492841076532133}, {1490, 3000, 0.5, 0.36433980763073276},
      {250, 3000, 0.0727, 0.9874248158049381}, {9, 10, 0.95, 0.4012630607616213},
  };
  for (const BcCase& c : cases) {
    CAPTURE(c.k);
    CAPTURE(c.n);
    CAPTURE(c.p);
    CHECK_REL(binomialCdf(c.k, c.n, c.p), c.ref, kRel);
  }
  // Closed form: P(X <= 0) = (1 - p)^n.
  CHECK_REL(binomialCdf(0, 3000, 0.001), std::pow(0.999, 3000.0), kRel);
  CHECK(binomialCdf(-1, 10, 0.3) == 0.0);
  CHECK(binomialCdf(10, 10, 0.3) == 1.0);
  CHECK(binomialCdf(0, 0, 0.3) == 1.0);
  CHECK(binomialCdf(4, 10, 0.0) == 1.0);
  CHECK(binomialCdf(4, 10, 1.0) == 0.0);
  CHECK(std::isnan(binomialCdf(4, 10, -0.1)));
  CHECK(std::isnan(binomialCdf(4, 10, 1.1)));
  CHECK(std::isnan(binomialCdf(4, -1, 0.5)));
}

TEST_CASE("statistics: exact McNemar matches scipy.stats.binomtest") {
  // ref = scipy.stats.binomtest(min(b, c), b + c, 0.5).pvalue (two-sided; for p = 1/2 it equals
  // min(1, 2 P(X <= min(b, c)))).
  CHECK_REL(mcnemarExactP(6, 0), 0.03125, kRel);
  CHECK_REL(mcnemarExactP(0, 6), 0.03125, kRel);
  CHECK_REL(mcnemarExactP(10, 4), 0.1795654296875, kRel);
  CHECK_REL(mcnemarExactP(50, 30), 0.03299261842647619, kRel);
  CHECK_REL(mcnemarExactP(3, 12), 0.03515625, kRel);
  CHECK(mcnemarExactP(10, 10) == 1.0);
  CHECK(mcnemarExactP(0, 1) == 1.0);
  CHECK(mcnemarExactP(0, 0) == 1.0);
  CHECK(std::isnan(mcnemarExactP(-1, 3)));
}

TEST_CASE("statistics: percentiles match numpy.percentile (linear)") {
  // Unsorted on purpose; percentile sorts its copy.
  const std::vector<double> v = {12.5, 3.0, 7.25, -1.5, 9.0, 4.75, 15.0, 0.5, 6.0, 11.0, 2.25, 8.5};
  struct PcCase {
    double pct, ref;
  };
  // ref = numpy.percentile(v, pct, method="linear")
  const PcCase cases[] = {{0, -1.5},    {0.135, -1.4703}, {1, -1.28},  {5, -0.3999999999999999},
                          {50, 6.625},  {95, 13.624999999999998},       {100, 15.0}};
  for (const PcCase& c : cases) {
    CAPTURE(c.pct);
    // numpy and std::lerp round the interpolation differently: a few ulps, far inside 1e-12.
    CHECK_REL(percentile(v, c.pct), c.ref, 1e-12);
  }
  CHECK(percentile({4.0}, 37.0) == 4.0);
  CHECK(std::isnan(percentile({}, 50.0)));
  CHECK(std::isnan(percentile(v, -1.0)));
  CHECK(std::isnan(percentile(v, 100.5)));
  CHECK(std::isnan(percentile({1.0, std::numeric_limits<double>::quiet_NaN()}, 50.0)));
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(percentile({1.0, 2.0, inf}, 25.0) == 1.5);
  CHECK(percentile({1.0, 2.0, inf}, 75.0) == inf);
  CHECK(percentile({-inf, 2.0}, 0.0) == -inf);
  CHECK(std::isnan(percentile({-inf, inf}, 50.0)));
}

TEST_CASE("statistics: mean and sample standard deviation match numpy") {
  const std::vector<double> v = {12.5, 3.0, 7.25, -1.5, 9.0, 4.75, 15.0, 0.5, 6.0, 11.0, 2.25, 8.5};
  // numpy.mean(v), numpy.std(v, ddof=1)
  const MeanStd s = meanStd(v);
  CHECK(s.n == 12);
  CHECK_REL(s.mean, 6.520833333333333, 1e-14);
  CHECK_REL(s.stddev, 4.981167184019375, 1e-14);
  // A large offset does not cancel the spread (two-pass).
  std::vector<double> shifted = v;
  for (double& x : shifted) x += 1e9;
  CHECK_REL(meanStd(shifted).stddev, 4.981167184019375, 1e-6);
  const MeanStd one = meanStd({3.0});
  CHECK(one.n == 1);
  CHECK(one.mean == 3.0);
  CHECK(std::isnan(one.stddev));
  const MeanStd none = meanStd({});
  CHECK(none.n == 0);
  CHECK(std::isnan(none.mean));
  CHECK(std::isnan(none.stddev));
}
