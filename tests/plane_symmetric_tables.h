#pragma once
// A test fixture shared by the aero and simulation suites (issue 18).
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "numeric_csv.h"

namespace chutesim::test {

// The shipped tables made plane-symmetric only (issue 18): the phi = 180 deg half (alpha in
// (180, 360)) with CN x 0.9 and Cm x 1.1, and the beta table's +-90 deg rows matched to the mean of
// the two halves at 90 and 270 deg, as the plane-symmetric model requires. Returns {alpha, beta} paths.
inline std::pair<std::string, std::string> planeSymmetricTables() {
  const std::string dir = CHUTESIM_SOURCE_DIR "/assets/aero/";
  NumericCsv alpha_table = readNumericCsv(dir + "static_alpha.csv");
  std::vector<std::vector<double>>& alpha = alpha_table.rows;
  std::map<double, std::pair<double, double>> at90, at270;  // mach -> (CN, Cm)
  for (auto& v : alpha) {
    if (v[0] > 180.0 && v[0] < 360.0) {
      v[3] *= 0.9;
      v[4] *= 1.1;
    }
    if (v[0] == 90.0) at90[v[1]] = {v[3], v[4]};
    if (v[0] == 270.0) at270[v[1]] = {v[3], v[4]};
  }
  NumericCsv beta_table = readNumericCsv(dir + "static_beta.csv");
  std::vector<std::vector<double>>& beta = beta_table.rows;
  for (auto& v : beta) {
    if (std::abs(v[0]) != 90.0) continue;
    const double sign = v[0] > 0 ? 1.0 : -1.0;
    v[2] = -sign * 0.5 * (at90[v[1]].first - at270[v[1]].first);
    v[3] = -sign * 0.5 * (at90[v[1]].second - at270[v[1]].second);
  }
  return {writeTempFile("chutesim_plane_alpha.csv", numericCsvText(alpha_table)),
          writeTempFile("chutesim_plane_beta.csv", numericCsvText(beta_table))};
}

}  // namespace chutesim::test
