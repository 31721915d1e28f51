#pragma once
// The files of a campaign folder: cases.csv (one row per case and strategy, appended as each
// finishes) and failures.csv (the cases that failed, with their diagnostic).
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/csv_reader.h"
#include "mc/dispersion.h"
#include "scene/scenario_spec.h"
#include "sim/case_result.h"

namespace chutesim::mc {

inline constexpr const char* kFailuresHeader = "case,strategy,seed_key,diagnostic";

// Riser labels in the order the simulation creates them ("drogue_1", ...).
std::vector<std::string> riserLabels(const ScenarioSpec& scene);
// A dispersed input as cases.csv shows it (issue 17): in the scene's unit (deg for angles, deg/s
// for rates, SI otherwise: the grammar's default unit of the attribute it disperses), the unit in
// the column's name ("initial.alpha_deg", "vehicle.mass_kg"; a factor has none). A draw's SI value
// times per_si is the value shown.
struct InputColumn {
  std::string name;
  double per_si;
};
InputColumn inputColumn(const std::string& dispersion_path);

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

// The (first, second) field pairs of the finished rows of an appended file whose header is `header`
// (cases.csv: case and strategy; a sweep's runs.csv: point and case); a torn last line is cut off the
// file. The first field must be an integer in [0, first_count); `check_row` may check more of each
// row (a strategy name) and throw. Throws std::runtime_error if the header differs (another scene
// or other dispersions), InputError at its file, line and column for a bad row.
using RowCheck = std::function<void(const CsvReader&)>;
// InputError at the row's case field when `case_index` is not of shard `shard_index`/`shard_count`.
void checkShardRow(const CsvReader& row, long long case_index, int shard_index, int shard_count);
std::set<std::pair<long, std::string>> finishedRows(const std::string& path, const std::string& header,
                                                  long first_count, const RowCheck& check_row);

// On resume, a file of rows keyed as finishedRows() keys them (failures.csv, a sweep's contacts.csv)
// keeps only the complete rows of what is finished (`done`): a torn tail is cut, and the rows of what
// is flown again are not kept twice. Written atomically, with `header`; `what` names the file.
void keepFinishedRows(const std::string& path, const std::string& header, const std::string& what,
                      const std::set<std::pair<long, std::string>>& done);

// The min total AoA of every completed row of a cases.csv, in file order.
struct CaseMin {
  long case_index = 0;
  std::string strategy;
  double min_alpha_total_deg = 0;
};
std::vector<CaseMin> completedMins(const std::string& cases_csv);

}  // namespace chutesim::mc
