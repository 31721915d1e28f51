// The most recent peak and trough of a sampled signal (paper III.A; src/sdr/README.md REQ-PT).
#include "chutesim/sdr/peak_tracker.h"

namespace chutesim::sdr {

void PeakTracker::reset() { *this = PeakTracker{}; }

void PeakTracker::add(double value) {
  // The first sample only starts the history: no trend, so no extremum yet.
  if (!m_has_prev) {
    m_has_prev = true;
    m_prev = value;
    return;
  }
  // Sign of the difference by comparison (no subtraction, so no overflow); equal samples keep the
  // previous trend, so a plateau is one extremum, recorded when the signal leaves it.
  const int step_sign = value > m_prev ? 1 : (value < m_prev ? -1 : 0);
  if (step_sign != 0) {
    // A change of sign of the difference: the previous sample was the extremum.
    if (m_trend > 0 && step_sign < 0) {
      m_peak = m_prev;
      m_has_peak = true;
    } else if (m_trend < 0 && step_sign > 0) {
      m_trough = m_prev;
      m_has_trough = true;
    }
    m_trend = step_sign;
  }
  m_prev = value;
}

double PeakTracker::percent() const {
  // 100 (current - trough) / (peak - trough) from the most recent peak and trough; -1 unknown.
  if (!m_has_peak || !m_has_trough || !(m_peak > m_trough)) return -1.0;
  return 100.0 * (m_prev - m_trough) / (m_peak - m_trough);  // m_prev is the latest sample
}

}  // namespace chutesim::sdr
