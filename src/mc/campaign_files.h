#pragma once
// The files of a campaign folder: cases.csv (one row per case and strategy, appended as each
// finishes) and failures.csv (the cases that failed, with their diagnostic).
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mc/dispersion.h"
#include "scene/scenario_spec.h"
#include "sim/case_result.h"

namespace chutesim::mc {

inline constexpr const char* kFailuresHeader = "case,strategy,seed_key,diagnostic";

// Riser labels in the order the simulation creates them ("drogue_1", ...).
std::vector<std::string> riserLabels(const ScenarioSpec& scene);
// The header: case, strategy, seed_key, one column per dispersion path, the results, wall_time_s last.
std::string casesHeader(const ScenarioSpec& scene, const std::vector<std::string>& riser_labels);
// With riser lines in the scene (issue 7) the header and rows also carry riser_contact (0/1),
// contact_zones (;-joined), peak_contact_force_N and riser_damage_J, before wall_time_s.
bool hasContactColumns(const ScenarioSpec& scene);
// With end="splashdown" they carry landing_time_s, landing_vertical_speed_mps,
// landing_horizontal_speed_mps, landing_x_m and landing_y_m (nan when not landed), after those.
bool hasLandingColumns(const ScenarioSpec& scene);
// Every header then has the release conditions over the open window (sim/case_result.h):
// sdr_window_frames, sdr_rss_frames, sdr_pitch_frames, sdr_both_frames, sdr_first_both_s.
// The optional column groups of a scene's cases.csv.
struct CaseColumns {
  bool contact = false;
  bool landing = false;
};
CaseColumns caseColumns(const ScenarioSpec& scene);
std::string casesRow(long case_index, const std::string& strategy, std::uint64_t seed_key,
                     const std::vector<DrawnValue>& drawn, const CaseResult& r,
                     const std::vector<std::string>& riser_labels, double wall_time_s, CaseColumns columns = {});
std::string failureRow(long case_index, const std::string& strategy, std::uint64_t seed_key, const std::string& why);

// The (case, strategy) pairs already in a cases.csv whose header is `header`; a torn last line is cut
// off the file. Throws std::runtime_error if the header differs (another scene or other dispersions).
std::set<std::pair<long, std::string>> finishedRows(const std::string& path, const std::string& header);

// On resume, failures.csv keeps only the complete rows of cases already finished (`done`): a torn
// tail is cut, and the failures of cases flown again are not kept twice. Written atomically.
void keepFinishedFailures(const std::string& path, const std::set<std::pair<long, std::string>>& done);

// The min total AoA of every completed row of a cases.csv, in file order.
struct CaseMin {
  long case_index = 0;
  std::string strategy;
  double min_alpha_total_deg = 0;
};
std::vector<CaseMin> completedMins(const std::string& cases_csv);

// Splits one CSV line (fields hold no commas or quotes except the quoted diagnostic, handled).
std::vector<std::string> splitCsv(const std::string& line);

}  // namespace chutesim::mc
