// REQ-PRED: the numeric predictor of paper section III.C. Flight-software rules: no allocation, no
// exceptions, no I/O; the only loops are the two integrations, each bounded by max_steps.
#include "chutesim/sdr/predictor_strategy.h"

#include <algorithm>
#include <cmath>

#include "sdr/integration_steps.h"
#include "sdr/ride_march.h"

namespace chutesim::sdr {
namespace {

double energyOf(const PredictorParams& p, const RotState& s, double qbar_Pa) {
  // eq. 31 with the sign of eq. 30 (energy_metric.h).
  return rotationalEnergy(p.energy, qbar_Pa, s.alpha, s.beta, s.wy, s.wz);
}

// Energies per RK4 step of the march: march_step_s / step_s rounded down, in [1, max_steps]; a
// march step that is not a finite number is one energy step (isfinite first: an ordered
// comparison with a NaN raises FE_INVALID).
int marchStride(const PredictorParams& p) {
  if (!std::isfinite(p.march_step_s)) return 1;
  return std::max(1, wholeSteps(p.march_step_s, p.step_s, std::max(1, p.max_steps)));
}

}  // namespace

Prediction predict(const PredictorParams& p, const RotState& start, double qbar_Pa, double vinf_mps,
                   double window_left_s, PredictionSink sink, void* context) {
  Prediction out;
  const double h = p.step_s;
  const int limit = p.max_steps > 0 ? p.max_steps : 0;
  // A non-positive or non-finite step is a configuration error; no march is possible. (isfinite
  // first: an ordered comparison with a NaN raises FE_INVALID.)
  if (!std::isfinite(h) || h <= 0) {
    out.hit_limit = true;
    return out;
  }

  // REQ-PRED-3, step (1): integrate by the latency (whole steps, then one partial step so that the
  // latency is exact): the physical release state of a release commanded now (t_go = 0).
  RotState s = start;
  const double latency = std::isfinite(p.latency_s) && p.latency_s > 0 ? p.latency_s : 0.0;
  bool clipped = false;
  const int n_latency = wholeSteps(latency, h, limit, &clipped);
  for (int i = 0; i < n_latency; ++i) s = rk4Step(p.vehicle, s, qbar_Pa, vinf_mps, h);
  out.steps = n_latency;
  if (clipped) {
    out.hit_limit = true;
  } else {
    const double rest = latency - static_cast<double>(n_latency) * h;
    if (rest > kStepFraction * h) {
      s = rk4Step(p.vehicle, s, qbar_Pa, vinf_mps, rest);
      ++out.steps;
    }
  }
  out.energy_now_J = energyOf(p, s, qbar_Pa);
  out.energy_min_J = out.energy_now_J;
  out.t_go_s = 0.0;
  if (sink) sink(context, PredictedPoint{0.0, s, out.energy_now_J});

  // REQ-PRED-1, step (2): march the release-command time t_k = k h to the window end (or to
  // max_steps), keeping the earliest strictly lowest energy (paper III.C: "if the computed energy
  // is lower than the stored value, the time is taken as the release time").
  const double window = std::isfinite(window_left_s) && window_left_s > 0 ? window_left_s : 0.0;
  const int n_march = wholeSteps(window, h, limit, &clipped);
  if (clipped) out.hit_limit = true;
  // REQ-PRED-11: RK4 steps every `stride` energies, the states between read from the march.
  const int stride = marchStride(p);
  RideMarch march(p.vehicle, s, qbar_Pa, vinf_mps, static_cast<double>(stride) * h, &out.steps,
                  (n_march + stride - 1) / stride);
  for (int k = 1; k <= n_march; ++k) {
    const double t = static_cast<double>(k) * h;
    s = march.at(t);
    const double e = energyOf(p, s, qbar_Pa);
    if (e < out.energy_min_J) {
      out.energy_min_J = e;
      out.t_go_s = t;
    }
    if (sink) sink(context, PredictedPoint{t, s, e});
  }
  return out;
}

Decision PredictorStrategy::step(const NavState& nav) {
  Decision d;
  const PredictorParams& p = m_params;
  // REQ-PRED-5: navStateValid screens every field, the window's times included, before any
  // arithmetic on them; bad input is an event and no prediction.
  const bool valid = screenFrame(nav, d);

  // REQ-PRED-8: predict only while the window is open (nothing can be released before it).
  if (valid && nav.window.open) {
    const RotState start{nav.alpha_rad, nav.beta_rad, nav.p_radps, nav.q_radps, nav.r_radps};
    const Prediction pr = predict(p, start, nav.qbar_Pa, nav.vinf_mps, nav.window.time_to_close_s);
    d.telemetry.t_go_s = pr.t_go_s;
    d.telemetry.energy_now_J = pr.energy_now_J;
    d.telemetry.energy_min_J = pr.energy_min_J;
    d.telemetry.prediction_known = true;
    d.telemetry.predictor_steps = pr.steps;
    if (pr.hit_limit) d.events |= kEventPredictorLimit;
    // REQ-PRED-8, the discreteness rule: the next chance to command is one frame later, so now is
    // the command time closest to the minimum when t_go < period / 2 (at 5 Hz: up to 0.1 s early,
    // or the next frame up to 0.1 s late). The latency is already in t_go (step 1 of predict),
    // so no tuning offset is applied here.
    if (pr.t_go_s >= 0 && pr.t_go_s < 0.5 * p.period_s) {
      d.release = true;
      d.reason = ReleaseReason::kMinimumNow;
      return d;
    }
  }

  // REQ-PRED-6: every strategy releases on the last frame before the window closes, whatever the
  // input (a minimum due now on that frame is reported as such, above).
  applyForcedClose(nav, p.period_s, d);
  return d;
}

}  // namespace chutesim::sdr
