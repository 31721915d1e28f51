#pragma once
// What a campaign says, per strategy and between strategies (DESIGN.md, "Outputs analysts expect";
// paper IV.A): the count below 90 deg total AoA with its exact Clopper-Pearson interval, the min
// total AoA percentiles, the attitude at bag extraction, and paired exact McNemar tests.
#include <ostream>
#include <string>
#include <vector>

#include "mc/statistics.h"

namespace chutesim::mc {

struct StrategySummary {
  std::string strategy;
  long n = 0;                 // completed cases
  long failed = 0;            // cases that failed (not in n)
  long below_90 = 0;          // min total AoA < 90 deg: apex forward (paper IV.A)
  stats::Interval below_90_ci;
  double p0135 = 0, p1 = 0, p5 = 0, p50 = 0;  // min total AoA percentiles, deg
  stats::MeanStd alpha_bag, beta_bag;         // at main bag extraction, deg
};

struct PairedTest {
  std::string a, b;
  long only_a = 0;  // cases apex forward under a, not b
  long only_b = 0;
  double p = 1;     // exact McNemar, two-sided
};

struct CampaignSummary {
  long cases = 0;   // distinct case indices
  std::vector<StrategySummary> strategies;
  std::vector<PairedTest> pairs;
};

// Reads a cases.csv (a campaign folder's, or a merged one) and summarises it.
CampaignSummary summarizeCases(const std::string& cases_csv);
std::string summaryJson(const CampaignSummary& s);
void printSummary(const CampaignSummary& s, std::ostream& out);

}  // namespace chutesim::mc
