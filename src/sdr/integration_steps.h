#pragma once
// Step counts of the robust strategy's integrations, computed in double and clamped before any loop
// (flight-software rule: every loop bounded whatever the parameters).
#include <algorithm>
#include <cmath>

namespace chutesim::sdr {

// Bound on the steps of one integration whatever the parameters (a 20 s horizon at 1 ms).
constexpr int kMaxIntegrationSteps = 20000;
// A remainder below this fraction of a step is the rounding of a ratio, not a step to take.
constexpr double kStepFraction = 1e-9;

// Whole steps of `step_s` in `span_s`, at most `limit` (0 for a non-positive or NaN input);
// `clipped` (optional) tells whether the limit cut them.
inline int wholeSteps(double span_s, double step_s, int limit, bool* clipped = nullptr) {
  if (clipped != nullptr) *clipped = false;
  if (!(step_s > 0) || !(span_s > 0)) return 0;
  const double n = std::floor(span_s / step_s * (1.0 + kStepFraction));
  if (clipped != nullptr) *clipped = n > static_cast<double>(limit);
  return static_cast<int>(std::min(n, static_cast<double>(limit)));
}

// Whole steps of `step_s` in `span_s`, at most kMaxIntegrationSteps.
inline int wholeSteps(double span_s, double step_s) { return wholeSteps(span_s, step_s, kMaxIntegrationSteps); }

// Equal steps of at most `max_step_s` that span `span_s`: the whole steps, plus one for a remainder.
inline int stepsCovering(double span_s, double max_step_s) {
  const int n = wholeSteps(span_s, max_step_s);
  const bool remainder = static_cast<double>(n) * max_step_s < span_s * (1.0 - kStepFraction);
  return remainder && n < kMaxIntegrationSteps ? n + 1 : n;
}

}  // namespace chutesim::sdr
