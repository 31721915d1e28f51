#pragma once
// The time series' columns, one table (JSBSim's output channels): each column is named once with
// its unit and the function that reads its value, so the CSV header, every row and the snapshot's
// flight numbers (sim/snapshot_fill.cpp) come from the same entry and cannot drift apart. The header of a column is "<name>_<unit>" ("alt_m"), or the
// name alone for a number without a unit ("mach", "quat_w").
#include <span>
#include <string_view>
#include <string>
#include <vector>

#include "chutesim/sdr/decision.h"
#include "chutesim/sdr/nav_state.h"
#include "sim/canopy.h"
#include "sim/capsule_sample.h"

namespace chutesim {

class PhysicsWorld;

// What a row reads: the capsule's truth, the flight software's last navigated frame (nav_known:
// one has been computed) and the strategy's telemetry of that frame. A value the frame did not
// compute is NaN, an empty cell.
struct RowInputs {
  const CapsuleSample& sample;
  const sdr::NavState& nav;
  bool nav_known;
  const sdr::Telemetry& telemetry;
};

struct TimeseriesColumn {
  const char* name;
  const char* unit;  // "" for a number without a unit
  double (*value)(const RowInputs&);
};

// One column per canopy, labelled "<name>_<label>_<unit>" ("T_drogue_1_N"): a canopy not in the
// world (stowed, or its riser gone) reads 0.
struct CanopyColumn {
  const char* name;
  const char* unit;
  double (*value)(const Canopy&, const PhysicsWorld&);
};

// The capsule's and the flight software's columns, in the order of the CSV.
std::span<const TimeseriesColumn> capsuleColumns();
// The canopies' columns: each of these in turn, for every canopy in scene order.
std::span<const CanopyColumn> canopyColumns();

// The capsule column whose header is `header` ("alpha_deg"); std::invalid_argument when none is.
// The snapshot fill takes its flight numbers from these, so each is defined once.
const TimeseriesColumn& capsuleColumn(std::string_view header);

// The CSV header for `canopies`.
std::vector<std::string> timeseriesHeader(const std::vector<Canopy>& canopies);
// One row, into `row` (cleared first; its capacity is kept).
void fillTimeseriesRow(const RowInputs& in, const std::vector<Canopy>& canopies, const PhysicsWorld& world,
                       std::vector<double>& row);

}  // namespace chutesim
