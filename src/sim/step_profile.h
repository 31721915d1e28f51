#pragma once
// Where a physics step's time goes (issue 19), stage by stage of Simulation::step: measured by the
// benchmark only (RunOptions::profile), never in a run of record. Unset, each stage boundary costs
// one branch.
#include <array>
#include <chrono>

namespace chutesim {

enum class StepStage {
  kSequence,        // mortars, bags, line stretch, the release (deployment_sequence.cpp)
  kFlightSoftware,  // navigation and the strategy at its rate (flight_software_rate_group.cpp)
  kRecording,       // rows and snapshots (recording.cpp, snapshot_fill.cpp)
  kAirLoads,        // gusts, capsule tables, canopy drag and apparent mass (air_loads.cpp)
  kPhysics,         // risers and Bullet (physics_world.cpp)
  kContacts,        // riser contact records (contact_recording.cpp)
  kSampling,        // the capsule's air data (capsule_sampling.cpp)
  kChecks,          // the fault check and the run's end (run_end.cpp, fault_check.cpp)
  kMetrics,         // peak loads and the minimum total AoA (load_tracking.cpp)
  kCount,
};

const char* stepStageName(StepStage stage);

struct StepProfile {
  static constexpr int kStages = static_cast<int>(StepStage::kCount);
  std::array<double, kStages> seconds{};
  std::array<long long, kStages> laps{};  // clock readings ending in each stage (each costs stepLapCost_s())
  long long steps = 0;
  // A stage's time per step, s, less the cost of its clock readings (`lap_cost_s` each).
  double perStep(StepStage stage, double lap_cost_s) const {
    const int i = static_cast<int>(stage);
    if (steps <= 0) return 0.0;
    return (seconds[static_cast<size_t>(i)] - static_cast<double>(laps[static_cast<size_t>(i)]) * lap_cost_s) /
           static_cast<double>(steps);
  }
};

// The time between a stage's start and the next boundary, added to that stage.
class StageClock {
 public:
  explicit StageClock(StepProfile* profile) : m_profile(profile) {
    if (m_profile) m_last = std::chrono::steady_clock::now();
  }
  void lap(StepStage stage) {
    if (!m_profile) return;
    const auto now = std::chrono::steady_clock::now();
    const auto i = static_cast<size_t>(stage);
    m_profile->seconds[i] += std::chrono::duration<double>(now - m_last).count();
    ++m_profile->laps[i];
    m_last = now;
  }

 private:
  StepProfile* m_profile;
  std::chrono::steady_clock::time_point m_last{};
};

// The cost of one lap() on this machine, s: the median of back-to-back readings.
double stepLapCost_s();

}  // namespace chutesim
