// The time, baseline (paper III.A) and modified baseline (paper III.B) release strategies.
// Requirement ids refer to src/sdr/README.md.
#include "chutesim/sdr/strategies.h"

#include <cmath>

namespace chutesim::sdr {
namespace {

// The tracker knows where the current sample stands: a peak and a trough exist and differ.
// (Checked on the tracker, not on percent() == -1: a sample below the last trough has a genuine
// negative percentage.)
bool percentKnown(const PeakTracker& t) { return t.hasPeak() && t.hasTrough() && t.peak() > t.trough(); }

// Paper III.B: -100 % at the last minimum, +100 % at the last maximum; -200 unknown (decision.h).
double pitchPercent(const PeakTracker& pitch) {
  return percentKnown(pitch) ? 2.0 * pitch.percent() - 100.0 : -200.0;
}


}  // namespace

Decision TimeStrategy::step(const NavState& nav) {
  // REQ-TIME-1: release on the first frame with the window open. The time strategy has no frame
  // period, so its forced release (REQ-GEN-3) is the window being open: an invalid frame with the
  // window open still releases, but as forced (REQ-GEN-2: never by the invalid data itself).
  Decision d;
  const bool valid = navStateValid(nav);
  if (!valid) d.events |= kEventInvalidInput;
  if (nav.window.open) {
    d.release = true;
    d.reason = valid ? ReleaseReason::kWindowOpen : ReleaseReason::kForcedAtClose;
    if (!valid) d.events |= kEventForcedAtClose;
  }
  return d;
}

void RssRateCondition::reset() {
  m_tracker.reset();
  m_last_radps = 0.0;
}

void RssRateCondition::add(const NavState& nav) {
  m_last_radps = std::sqrt(nav.q_radps * nav.q_radps + nav.r_radps * nav.r_radps);
  m_tracker.add(m_last_radps);
}

// Paper III.A: the RSS-rate percentage is known, decreasing and below the trigger (REQ-BASE-2..4).
bool RssRateCondition::holds(double trigger_pct) const {
  return percentKnown(m_tracker) && m_tracker.decreasing() && m_tracker.percent() < trigger_pct;
}

// On an invalid frame the rate reported is the last valid one (REQ-GEN-2).
void RssRateCondition::report(Telemetry& telemetry) const {
  telemetry.rss_rate_radps = m_last_radps;
  telemetry.rss_pct_known = percentKnown(m_tracker);
  telemetry.rss_pct = telemetry.rss_pct_known ? m_tracker.percent() : -1.0;
}

void BaselineStrategy::reset() { m_rss.reset(); }

Decision BaselineStrategy::step(const NavState& nav) {
  Decision d;
  if (navStateValid(nav)) {
    // REQ-BASE-1: track the RSS of pitch and yaw rate, every valid frame, window open or not.
    m_rss.add(nav);
    d.telemetry.rss_condition = m_rss.holds(m_params.trigger_pct);
    if (nav.window.open && d.telemetry.rss_condition) {
      d.release = true;
      d.reason = ReleaseReason::kRssCondition;
    }
  } else {
    // REQ-GEN-2: reported, not tracked, never a release by itself.
    d.events |= kEventInvalidInput;
  }
  m_rss.report(d.telemetry);
  applyForcedClose(nav, m_params.period_s, d);
  return d;
}

void ModifiedStrategy::reset() {
  m_rss.reset();
  m_pitch.reset();
}

Decision ModifiedStrategy::step(const NavState& nav) {
  Decision d;
  if (navStateValid(nav)) {
    // REQ-MOD-1: the baseline's RSS tracker plus a tracker of the signed pitch rate.
    m_rss.add(nav);
    m_pitch.add(nav.q_radps);
    d.telemetry.rss_condition = m_rss.holds(m_params.trigger_pct);
    // REQ-MOD-3: the pitch rate near its zero crossing (|pct| within the band), moving the way
    // `direction` says (src/sdr/README.md: decreasing selects the high-alpha zero-rate point).
    const double pitch_pct = pitchPercent(m_pitch);
    const bool moving_right_way = m_params.direction == PitchDirection::kDecreasing ? m_pitch.decreasing()
                                                                                    : m_pitch.increasing();
    d.telemetry.pitch_condition =
        percentKnown(m_pitch) && std::fabs(pitch_pct) <= m_params.pitch_band_pct && moving_right_way;
    // REQ-MOD-2: after fallback_after_s of open window the RSS condition alone suffices.
    const bool fallback = nav.window.open && nav.window.time_since_open_s >= m_params.fallback_after_s;
    if (fallback) d.events |= kEventFallback;
    if (nav.window.open && d.telemetry.rss_condition) {
      if (d.telemetry.pitch_condition) {
        d.release = true;
        d.reason = ReleaseReason::kRssAndPitch;
      } else if (fallback) {
        d.release = true;
        d.reason = ReleaseReason::kRssCondition;
      }
    }
  } else {
    // REQ-GEN-2: reported, not tracked, never a release by itself.
    d.events |= kEventInvalidInput;
  }
  m_rss.report(d.telemetry);
  d.telemetry.pitch_pct = pitchPercent(m_pitch);
  d.telemetry.pitch_pct_known = percentKnown(m_pitch);
  applyForcedClose(nav, m_params.period_s, d);
  return d;
}

}  // namespace chutesim::sdr
