#pragma once
// The release strategies of the paper (section III) plus the no-SDR time trigger.
#include "chutesim/sdr/peak_tracker.h"
#include "chutesim/sdr/strategy.h"

namespace chutesim::sdr {

// REQ-TIME: release at window open (the no-SDR reference).
class TimeStrategy final : public Strategy {
 public:
  const char* name() const override { return "time"; }
  void reset() override {}
  Decision step(const NavState& nav) override;
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<TimeStrategy>(*this); }
};

// The RSS of pitch and yaw rate, sqrt(q^2 + r^2), through its peak tracker (paper III.A): the
// condition the baseline releases on and the modified baseline shares.
class RssRateCondition {
 public:
  void reset();
  void add(const NavState& nav);                // valid frames only
  bool holds(double trigger_pct) const;         // percentage known, decreasing, below the trigger
  void report(Telemetry& telemetry) const;      // rss_rate_radps (the last valid) and rss_pct

 private:
  PeakTracker m_tracker;
  double m_last_radps = 0;
};

struct BaselineParams {
  double trigger_pct = 35.0;  // release when the RSS-rate percentage is decreasing and below this (paper III.A)
  double period_s = 0.025;    // frame period of the strategy (40 Hz), for the forced release at close
};

// REQ-BASE: minimum RSS of pitch and yaw rate (paper III.A).
class BaselineStrategy final : public Strategy {
 public:
  explicit BaselineStrategy(const BaselineParams& p = {}) : m_params(p) {}
  const char* name() const override { return "baseline"; }
  void reset() override;
  Decision step(const NavState& nav) override;
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<BaselineStrategy>(*this); }

 private:
  BaselineParams m_params;
  RssRateCondition m_rss;
};

// Which way the pitch rate must be moving for the pitch-rate condition (src/sdr/README.md derives
// which is right from the phase plane; the paper's text and figure 12 disagree).
enum class PitchDirection { kDecreasing, kIncreasing };

struct ModifiedParams {
  double trigger_pct = 35.0;        // RSS-rate condition, as the baseline
  double pitch_band_pct = 50.0;     // pitch-rate percentage within +-this (paper III.B)
  PitchDirection direction = PitchDirection::kDecreasing;
  double fallback_after_s = 3.0;    // after this long in the window, the baseline condition alone
  double period_s = 0.025;
};

// REQ-MOD: the baseline plus the pitch-rate condition (paper III.B).
class ModifiedStrategy final : public Strategy {
 public:
  explicit ModifiedStrategy(const ModifiedParams& p = {}) : m_params(p) {}
  const char* name() const override { return "modified"; }
  void reset() override;
  Decision step(const NavState& nav) override;
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<ModifiedStrategy>(*this); }

 private:
  ModifiedParams m_params;
  RssRateCondition m_rss;
  PeakTracker m_pitch;
};

}  // namespace chutesim::sdr
