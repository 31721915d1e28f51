#pragma once
// The most recent peak and trough of a sampled signal, and where the current sample stands between
// them (paper III.A: "records the most recent peak and trough of the oscillation"). A local extremum
// is a sample that the signal turns away from (the sign of the difference changes).
namespace chutesim::sdr {

class PeakTracker {
 public:
  void reset();
  // Feeds one sample (finite values only; the caller screens inputs).
  void add(double value);
  bool hasPeak() const { return m_has_peak; }
  bool hasTrough() const { return m_has_trough; }
  double peak() const { return m_peak; }
  double trough() const { return m_trough; }
  // 100 (at the last peak) .. 0 (at the last trough); -1 until both exist or if they coincide.
  double percent() const;
  bool decreasing() const { return m_trend < 0; }
  bool increasing() const { return m_trend > 0; }

 private:
  bool m_has_prev = false, m_has_peak = false, m_has_trough = false;
  double m_prev = 0, m_peak = 0, m_trough = 0;  // m_prev: the latest sample
  int m_trend = 0;  // sign of the last nonzero difference
};

}  // namespace chutesim::sdr
