// REQ-ROB: the robust release strategy (robust_strategy.h). Flight-software rules: no allocation,
// no exceptions, no I/O; every loop bounded by max_candidates and by the step counts of the window
// and the horizon, which are computed and clamped before the loops.
#include "sdr/robust_strategy.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/math_constants.h"

namespace chutesim::sdr {
namespace {

// Bound on the steps of one integration whatever the parameters (a 20 s horizon at 1 ms).
constexpr int kMaxSteps = 20000;
// A remainder below this fraction of a step is the rounding of a ratio, not a step to take.
constexpr double kStepFraction = 1e-9;

double alphaTotalDeg(const RotState& s) {
  return std::acos(std::clamp(std::cos(s.alpha) * std::cos(s.beta), -1.0, 1.0)) * kRadToDeg;
}

int wholeSteps(double span_s, double step_s) {
  if (!(step_s > 0) || !(span_s > 0)) return 0;
  const double n = std::floor(span_s / step_s * (1.0 + kStepFraction));
  return static_cast<int>(std::min(n, static_cast<double>(kMaxSteps)));
}

// `s` integrated by exactly `span_s`: whole steps of `h`, then the remainder.
RotState integrate(const VehicleModel& m, RotState s, double qbar, double v, double span_s, double h, int* steps) {
  const int n = wholeSteps(span_s, h);
  for (int i = 0; i < n; ++i) s = rk4Step(m, s, qbar, v, h);
  *steps += n;
  const double rest = span_s - static_cast<double>(n) * h;
  if (rest > kStepFraction * h) {
    s = rk4Step(m, s, qbar, v, rest);
    ++*steps;
  }
  return s;
}

}  // namespace

double freeFlightMinAlphaTotalDeg(const VehicleModel& m, const RotState& s0, double qbar, double v, double horizon_s,
                                  double h, int* steps, double give_up_at_deg) {
  RotState s = s0;
  double lowest = alphaTotalDeg(s);
  const int n = wholeSteps(horizon_s, h);
  int taken = 0;
  while (taken < n && lowest > give_up_at_deg) {
    s = rk4Step(m, s, qbar, v, h);
    lowest = std::min(lowest, alphaTotalDeg(s));
    ++taken;
  }
  if (steps != nullptr) *steps += taken;
  return lowest;
}

RobustPrediction predictRobust(const RobustParams& p, const VehicleModel& free_flight, const RotState& start,
                               double qbar, double v, double window_left_s, double hint_s) {
  RobustPrediction out;
  const double h = p.ride_step_s;
  if (!(h > 0) || !std::isfinite(h)) return out;
  const int per_candidate = std::max(1, static_cast<int>(std::lround(p.candidate_spacing_s / h)));
  const double spacing = static_cast<double>(per_candidate) * h;
  const double window = std::isfinite(window_left_s) && window_left_s > 0 ? window_left_s : 0.0;
  const int candidates = std::min(wholeSteps(window, spacing) + 1, std::clamp(p.max_candidates, 1, kMaxCandidates));
  const double latency = std::isfinite(p.latency_s) && p.latency_s > 0 ? p.latency_s : 0.0;

  // The physical release states of the candidates. The ride is autonomous (constant q and V), so
  // the release state of a command at t_k is the state at t_k + latency of the ride from now: one
  // march from the start integrated by the latency (as the predictor's t = 0 point, REQ-PRED-3).
  std::array<RotState, kMaxCandidates> release;
  release[0] = integrate(p.vehicle, start, qbar, v, latency, h, &out.steps);
  for (int k = 1; k < candidates; ++k) {
    release[static_cast<std::size_t>(k)] =
        integrate(p.vehicle, release[static_cast<std::size_t>(k - 1)], qbar, v, spacing, h, &out.steps);
  }

  // Branch and bound over the free flights. Now is scored in full (its score is reported); then the
  // hint (last frame's best, a frame on), which usually sets the bar high at once; then the rest in
  // order. A candidate stops as soon as its minimum falls to the bar: it cannot win. Ties go to
  // the earliest (waiting for the same outcome gains nothing), so a candidate earlier than the best
  // so far stops only below the bar. The choice is that of scoring every candidate in full.
  int best = -1;
  const auto score = [&](int k) {
    const double bar = best < 0 ? -1.0 : k < best ? std::nextafter(out.score_best_deg, -1.0) : out.score_best_deg;
    const double raw = freeFlightMinAlphaTotalDeg(free_flight, release[static_cast<std::size_t>(k)], qbar, v,
                                                  p.free_flight_s, p.free_step_s, &out.steps, bar);
    // A prediction that is not a number (a model gone wrong) scores below every real one (-1 deg).
    const double s = std::isnan(raw) ? -1.0 : raw;
    if (best < 0 || s > out.score_best_deg || (s == out.score_best_deg && k < best)) {
      out.score_best_deg = s;
      best = k;
    }
    ++out.candidates;
    return s;
  };
  out.score_now_deg = score(0);
  const double hint_k = std::isfinite(hint_s) ? std::round(hint_s / spacing) : -1.0;
  const int hinted = hint_k >= 1.0 && hint_k < static_cast<double>(candidates) ? static_cast<int>(hint_k) : 0;
  if (hinted > 0) score(hinted);
  for (int k = 1; k < candidates; ++k) {
    if (k != hinted) score(k);
  }
  out.t_best_s = static_cast<double>(best) * spacing;
  return out;
}

RobustStrategy::RobustStrategy(const RobustParams& p) : m_params(p), m_free_flight(p.vehicle) {
  m_free_flight.chute_drag_area_m2 = 0.0;  // after release the drogues are gone
}

Decision RobustStrategy::step(const NavState& nav) {
  Decision d;
  const RobustParams& p = m_params;
  // REQ-ROB-2: every input is screened before any arithmetic on it; bad input is an event, never
  // a release by itself.
  const bool valid = screenFrame(nav, d);

  // REQ-ROB-1: search only while the window is open; release when the best candidate is now (less
  // than half a frame ahead: the next chance to command is a frame later).
  if (valid && nav.window.open) {
    const RotState start{nav.alpha_rad, nav.beta_rad, nav.p_radps, nav.q_radps, nav.r_radps};
    // The hint: the best candidate of the last frame, one frame nearer now (a search order only).
    const double hint = m_last_best_s >= 0 ? m_last_best_s - p.period_s : -1.0;
    const RobustPrediction pr =
        predictRobust(p, m_free_flight, start, nav.qbar_Pa, nav.vinf_mps, nav.window.time_to_close_s, hint);
    m_last_best_s = pr.candidates > 0 ? pr.t_best_s : -1.0;
    d.telemetry.t_go_s = pr.t_best_s;
    d.telemetry.t_go_known = pr.candidates > 0;
    d.telemetry.predictor_steps = pr.steps;
    // Only a real score can release: with none (every prediction NaN) the strategy waits, and the
    // close forces the release (REQ-ROB-3).
    if (pr.candidates > 0 && pr.score_best_deg >= 0 && pr.t_best_s >= 0 && pr.t_best_s < 0.5 * p.period_s) {
      d.release = true;
      d.reason = ReleaseReason::kBestOutcomeNow;
      return d;
    }
  }

  // REQ-ROB-3 (REQ-GEN-3): release forced on the last frame before the window closes.
  applyForcedClose(nav, p.period_s, d);
  return d;
}

}  // namespace chutesim::sdr
