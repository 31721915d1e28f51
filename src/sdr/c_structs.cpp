// The conversions of chutesim/sdr/c_structs.h: field by field, nothing computed.
#include "chutesim/sdr/c_structs.h"

namespace chutesim::sdr {

NavState navState(const chutesim_sdr_nav& in) {
  NavState nav;
  nav.t_s = in.t_s;
  nav.altitude_m = in.altitude_m;
  nav.alpha_rad = in.alpha_rad;
  nav.beta_rad = in.beta_rad;
  nav.p_radps = in.p_radps;
  nav.q_radps = in.q_radps;
  nav.r_radps = in.r_radps;
  nav.qbar_Pa = in.qbar_Pa;
  nav.vinf_mps = in.vinf_mps;
  nav.window.open = in.window_open != 0;
  nav.window.time_since_open_s = in.time_since_open_s;
  nav.window.time_to_close_s = in.time_to_close_s;
  return nav;
}

chutesim_sdr_decision cDecision(const Decision& d) {
  const Telemetry& t = d.telemetry;
  chutesim_sdr_decision out{};
  out.release = d.release ? 1 : 0;
  out.reason = static_cast<int32_t>(d.reason);
  out.events = d.events;
  out.known = (t.rss_pct_known ? CHUTESIM_SDR_KNOWN_RSS_PCT : 0u) | (t.pitch_pct_known ? CHUTESIM_SDR_KNOWN_PITCH_PCT : 0u) |
              (t.prediction_known ? CHUTESIM_SDR_KNOWN_PREDICTION : 0u) | (t.t_go_known ? CHUTESIM_SDR_KNOWN_T_GO : 0u) |
              (t.score_known ? CHUTESIM_SDR_KNOWN_SCORE : 0u);
  out.rss_rate_radps = t.rss_rate_radps;
  out.rss_pct = t.rss_pct;
  out.pitch_pct = t.pitch_pct;
  out.rss_condition = t.rss_condition ? 1 : 0;
  out.pitch_condition = t.pitch_condition ? 1 : 0;
  out.t_go_s = t.t_go_s;
  out.energy_now_J = t.energy_now_J;
  out.energy_min_J = t.energy_min_J;
  out.score_now_deg = t.score_now_deg;
  out.score_best_deg = t.score_best_deg;
  out.predictor_steps = t.predictor_steps;
  return out;
}

}  // namespace chutesim::sdr
