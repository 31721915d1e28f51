// REQ-ROB: the robust release strategy (robust_strategy.h). Flight-software rules: no allocation,
// no exceptions, no I/O; every loop bounded by max_candidates and by the step counts of the window
// and the horizon, which are computed and clamped before the loops.
#include "chutesim/sdr/robust_strategy.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sdr/free_flight_score.h"
#include "sdr/integration_steps.h"
#include "sdr/ride_march.h"

namespace chutesim::sdr {
namespace {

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

RobustPrediction predictRobust(const RobustParams& p, const VehicleModel& free_flight, const RotState& start,
                               double qbar, double v, double window_left_s, double hint_s) {
  RobustPrediction out;
  const double h = p.ride_step_s, spacing = p.candidate_spacing_s;
  if (!(h > 0) || !std::isfinite(h) || !(spacing > 0) || !std::isfinite(spacing)) return out;
  const double window = std::isfinite(window_left_s) && window_left_s > 0 ? window_left_s : 0.0;
  const int candidates = std::min(wholeSteps(window, spacing) + 1, std::clamp(p.max_candidates, 1, kMaxCandidates));
  const double latency = std::isfinite(p.latency_s) && p.latency_s > 0 ? p.latency_s : 0.0;

  // The physical release states of the candidates. The ride is autonomous (constant q and V), so
  // the release state of a command at t_k is the state at t_k + latency of the ride from now: one
  // march from the start integrated by the latency (as the predictor's t = 0 point, REQ-PRED-3),
  // read at every candidate (ride_march.h).
  std::array<RotState, kMaxCandidates> release;
  RideMarch ride(p.vehicle, integrate(p.vehicle, start, qbar, v, latency, h, &out.steps), qbar, v, h, &out.steps);
  for (int k = 0; k < candidates; ++k) release[static_cast<std::size_t>(k)] = ride.at(static_cast<double>(k) * spacing);

  // Branch and bound over the free flights. A candidate's score is at most its total angle of
  // attack at release (the minimum is taken from t = 0), so that angle orders the search and prunes
  // it. Now is scored first and in full (its score is reported); then the hint (last frame's best, a
  // frame on; the last candidate when the hint has passed the window's end), which usually sets the
  // bar high at once; then the rest from the highest angle at release down. A candidate stops as
  // soon as its minimum falls to the bar: it cannot win; one whose angle at release is already at
  // the bar takes no step. Ties go to the earliest (waiting for the same outcome gains nothing), so
  // a candidate earlier than the best so far stops only below the bar. The choice is that of
  // scoring every candidate in full, in any order.
  std::array<double, kMaxCandidates> at_release;
  std::array<int, kMaxCandidates> order;
  for (int k = 0; k < candidates; ++k) {
    // A release state that is not a number scores -1 deg (below every real score, as below); so
    // its bound, which also keeps the sort's order strict.
    const double at = alphaTotalDeg(release[static_cast<std::size_t>(k)]);
    at_release[static_cast<std::size_t>(k)] = std::isnan(at) ? -1.0 : at;
    order[static_cast<std::size_t>(k)] = k;
  }
  const double hint_k = std::isfinite(hint_s) ? std::round(hint_s / spacing) : -1.0;
  const int hinted = hint_k >= 1.0 ? static_cast<int>(std::min(hint_k, static_cast<double>(candidates - 1))) : 0;
  if (hinted > 0) std::swap(order[1], order[static_cast<std::size_t>(hinted)]);
  const int first_sorted = hinted > 0 ? 2 : 1;
  if (first_sorted < candidates) {
    std::sort(order.begin() + first_sorted, order.begin() + candidates, [&](int a, int b) {
      const double ha = at_release[static_cast<std::size_t>(a)], hb = at_release[static_cast<std::size_t>(b)];
      return ha > hb || (ha == hb && a < b);
    });
  }
  int best = -1;
  for (int i = 0; i < candidates; ++i) {
    const int k = order[static_cast<std::size_t>(i)];
    const double bar = best < 0 ? -1.0 : k < best ? std::nextafter(out.score_best_deg, -1.0) : out.score_best_deg;
    const double at = at_release[static_cast<std::size_t>(k)];
    const double raw = at <= bar ? at
                                 : freeFlightMinAlphaTotalDeg(free_flight, release[static_cast<std::size_t>(k)], qbar, v,
                                                              p.free_flight_s, p.free_step_s, &out.steps, bar);
    // A prediction that is not a number (a model gone wrong) scores below every real one (-1 deg).
    const double s = std::isnan(raw) ? -1.0 : raw;
    if (k == 0) out.score_now_deg = s;
    if (best < 0 || s > out.score_best_deg || (s == out.score_best_deg && k < best)) {
      out.score_best_deg = s;
      best = k;
    }
    ++out.candidates;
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
    d.telemetry.score_now_deg = pr.score_now_deg;
    d.telemetry.score_best_deg = pr.score_best_deg;
    d.telemetry.score_known = pr.candidates > 0;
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
