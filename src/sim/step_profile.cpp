#include "sim/step_profile.h"

#include <algorithm>
#include <vector>

namespace chutesim {

const char* stepStageName(StepStage stage) {
  switch (stage) {
    case StepStage::kSequence: return "deployment sequence";
    case StepStage::kFlightSoftware: return "navigation and flight software";
    case StepStage::kRecording: return "recording";
    case StepStage::kAirLoads: return "air loads (gusts, capsule, canopies)";
    case StepStage::kPhysics: return "physics (risers, Bullet)";
    case StepStage::kContacts: return "contact records";
    case StepStage::kSampling: return "capsule air data";
    case StepStage::kChecks: return "fault check, run end";
    case StepStage::kMetrics: return "loads and metrics";
    case StepStage::kCount: break;
  }
  return "?";
}

double stepLapCost_s() {
  StepProfile profile;
  std::vector<double> per_lap;
  for (int trial = 0; trial < 21; ++trial) {
    StageClock clock(&profile);
    const auto start = std::chrono::steady_clock::now();
    constexpr int kLaps = 2000;
    for (int i = 0; i < kLaps; ++i) clock.lap(StepStage::kSequence);
    per_lap.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / kLaps);
  }
  std::nth_element(per_lap.begin(), per_lap.begin() + 10, per_lap.end());
  return per_lap[10];
}

}  // namespace chutesim
