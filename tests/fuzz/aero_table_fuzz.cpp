// libFuzzer target: arbitrary bytes as an aero-table CSV, for each of the three table layouts (the
// first byte picks one), then interpolation across and beyond the parsed grid. Any InputError is a
// correct answer; anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "aero/grid_table.h"
#include "core/input_error.h"

namespace {

struct Layout {
  std::vector<std::string> axes;
  std::vector<std::string> values;
  double period;
};

const Layout kLayouts[] = {
    {{"alpha_deg", "mach"}, {"CA", "CN", "Cm"}, 360.0},
    {{"beta_deg", "mach"}, {"CY", "Cn"}, 0.0},
    {{"alpha_total_deg"}, {"Cmq"}, 0.0},
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Layout& layout = kLayouts[data[0] % 3];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    chutesim::GridTable table = chutesim::GridTable::parse(text, "fuzz.csv", layout.axes, layout.values);
    if (layout.period > 0) table.setPeriodic(layout.period);
    const std::vector<double>& x = table.axis(0);
    const std::vector<double>& y = layout.axes.size() > 1 ? table.axis(1) : x;
    double sink = 0;
    for (int v = 0; v < static_cast<int>(layout.values.size()); ++v) {
      for (double px : {x.front() - 1.0, x.front(), 0.5 * (x.front() + x.back()), x.back(), x.back() + 1e6}) {
        for (double py : {y.front() - 1.0, y.back(), 0.5 * (y.front() + y.back())}) sink += table.eval(v, px, py);
      }
    }
    // A parsed table holds finite numbers only, and interpolation of finite numbers stays finite
    // unless the values are near the overflow limit; a NaN here is a reader bug.
    if (std::isnan(sink)) __builtin_trap();
  } catch (const chutesim::InputError&) {
  }
  return 0;
}
