#include "mc/campaign_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/csv_reader.h"
#include "core/input_error.h"
#include "core/json_string.h"
#include "core/number_format.h"
#include "core/quoted_input.h"
#include "mc/campaign_files.h"
#include "chutesim/sdr/strategy_names.h"

namespace chutesim::mc {
namespace {

struct Row {
  long case_index = 0;
  bool completed = false;
  bool apex_forward = false;
  double min_alpha_total = 0, alpha_bag = 0, beta_bag = 0;
  bool contact = false;
  std::string zones;
  double peak_contact = 0, damage = 0;
  double landing_vz = 0, landing_vh = 0, landing_x = 0, landing_y = 0;  // nan when not landed
};

LandingPercentiles landingPercentiles(const std::vector<double>& values) {
  LandingPercentiles p;
  p.p1 = stats::percentile(values, 1.0);
  p.p5 = stats::percentile(values, 5.0);
  p.p50 = stats::percentile(values, 50.0);
  p.p95 = stats::percentile(values, 95.0);
  p.p99 = stats::percentile(values, 99.0);
  p.max = stats::percentile(values, 100.0);  // type 7: the largest value
  return p;
}

std::string percentilesJson(const LandingPercentiles& p) {
  return "{\"1\": " + jsonNumber(p.p1) + ", \"5\": " + jsonNumber(p.p5) + ", \"50\": " + jsonNumber(p.p50) +
         ", \"95\": " + jsonNumber(p.p95) +
         ", \"99\": " + jsonNumber(p.p99) + ", \"max\": " + jsonNumber(p.max) + "}";
}

}  // namespace

CampaignSummary summarizeCases(const std::string& cases_csv) {
  CsvReader in(cases_csv, "cases file");
  if (!in.next()) throw std::runtime_error(cases_csv + " is empty");
  in.takeHeader();
  const size_t c_case = in.columnOf("case"), c_strategy = in.columnOf("strategy"), c_outcome = in.columnOf("outcome");
  const size_t c_min = in.columnOf("min_alpha_total_deg"), c_apex = in.columnOf("apex_forward");
  const size_t c_a = in.columnOf("alpha_at_bag_extraction_deg"), c_b = in.columnOf("beta_at_bag_extraction_deg");
  const bool contact = in.hasColumn("riser_contact");
  const size_t c_contact = contact ? in.columnOf("riser_contact") : 0, c_zones = contact ? in.columnOf("contact_zones") : 0;
  const size_t c_peak = contact ? in.columnOf("peak_contact_force_N") : 0;
  const size_t c_damage = contact ? in.columnOf("riser_damage_J") : 0;
  const bool landing = in.hasColumn("landing_time_s");
  const size_t c_vz = landing ? in.columnOf("landing_vertical_speed_mps") : 0;
  const size_t c_vh = landing ? in.columnOf("landing_horizontal_speed_mps") : 0;
  const size_t c_x = landing ? in.columnOf("landing_x_m") : 0, c_y = landing ? in.columnOf("landing_y_m") : 0;
  std::vector<std::string> order;                  // strategies in order of first appearance
  std::map<std::string, std::map<long, Row>> rows;  // strategy -> case -> row
  std::set<long> cases;
  while (in.next()) {
    if (in.line().empty()) continue;
    if (in.size() != in.header().size()) {
      throw InputError(fileLocation(cases_csv, static_cast<int>(in.lineNumber())),
                       std::to_string(in.size()) + " fields, the header has " + std::to_string(in.header().size()));
    }
    Row r;
    r.case_index = static_cast<long>(in.integer(c_case, 0, std::numeric_limits<long>::max()));
    r.completed = in.field(c_outcome) == "completed";
    r.apex_forward = in.field(c_apex) == "1";
    // A failed case leaves nan where it has no value.
    r.min_alpha_total = in.number(c_min, NonFinite::kAllowed);
    r.alpha_bag = in.number(c_a, NonFinite::kAllowed);
    r.beta_bag = in.number(c_b, NonFinite::kAllowed);
    if (contact) {
      r.contact = in.field(c_contact) == "1";
      r.zones = in.field(c_zones);
      r.peak_contact = in.number(c_peak, NonFinite::kAllowed);
      r.damage = in.number(c_damage, NonFinite::kAllowed);
    }
    if (landing) {  // nan when the case did not land
      r.landing_vz = in.number(c_vz, NonFinite::kAllowed);
      r.landing_vh = in.number(c_vh, NonFinite::kAllowed);
      r.landing_x = in.number(c_x, NonFinite::kAllowed);
      r.landing_y = in.number(c_y, NonFinite::kAllowed);
    }
    const std::string& s = in.field(c_strategy);
    if (!sdr::isStrategyName(s)) throw InputError(in.at(c_strategy), "unknown strategy " + quotedInput(s));
    if (!rows.count(s)) order.push_back(s);
    rows[s][r.case_index] = r;
    cases.insert(r.case_index);
  }
  CampaignSummary out;
  out.cases = static_cast<long>(cases.size());
  for (const std::string& s : order) {
    StrategySummary ss;
    ss.strategy = s;
    std::vector<double> mins, alphas, betas, damages;
    std::vector<double> landing_vz, landing_vh, landing_x, landing_y;
    ss.has_contact = contact;
    ss.has_landing = landing;
    for (const auto& [k, r] : rows[s]) {
      if (!r.completed) {
        ++ss.failed;
        continue;
      }
      ++ss.n;
      if (contact) {
        ss.riser_contact += r.contact ? 1 : 0;
        std::stringstream zs(r.zones);
        for (std::string z; std::getline(zs, z, ';');) {
          if (z.empty()) continue;
          auto it = std::find_if(ss.contact_zones.begin(), ss.contact_zones.end(), [&](const auto& e) { return e.first == z; });
          if (it == ss.contact_zones.end()) ss.contact_zones.emplace_back(z, 1);
          else ++it->second;
        }
        ss.peak_contact_force_N = std::max(ss.peak_contact_force_N, r.peak_contact);
        ss.max_riser_damage_J = std::max(ss.max_riser_damage_J, r.damage);
        damages.push_back(r.damage);
      }
      if (landing && std::isfinite(r.landing_vz) && std::isfinite(r.landing_vh) && std::isfinite(r.landing_x) &&
          std::isfinite(r.landing_y)) {
        landing_vz.push_back(r.landing_vz);
        landing_vh.push_back(r.landing_vh);
        landing_x.push_back(r.landing_x);
        landing_y.push_back(r.landing_y);
      }
      ss.below_90 += r.apex_forward ? 1 : 0;
      mins.push_back(r.min_alpha_total);
      alphas.push_back(r.alpha_bag);
      betas.push_back(r.beta_bag);
    }
    ss.below_90_ci = stats::clopperPearson(ss.below_90, ss.n, 0.95);
    ss.p0135 = stats::percentile(mins, 0.135);
    ss.p1 = stats::percentile(mins, 1.0);
    ss.p5 = stats::percentile(mins, 5.0);
    ss.p50 = stats::percentile(mins, 50.0);
    ss.alpha_bag = stats::meanStd(alphas);
    ss.beta_bag = stats::meanStd(betas);
    ss.riser_damage = stats::meanStd(damages);
    if (landing) {
      ss.landed = static_cast<long>(landing_vz.size());
      ss.vertical_speed_mps = landingPercentiles(landing_vz);
      ss.horizontal_speed_mps = landingPercentiles(landing_vh);
      ss.landing_point_m = stats::meanCovariance2(landing_x, landing_y);
      ss.landing_ellipse_m = stats::sigmaEllipse(ss.landing_point_m.xx, ss.landing_point_m.xy, ss.landing_point_m.yy, 3.0);
    }
    out.strategies.push_back(ss);
  }
  // Paired: only the cases both strategies completed.
  for (size_t i = 0; i < order.size(); ++i) {
    for (size_t j = i + 1; j < order.size(); ++j) {
      PairedTest t;
      t.a = order[i];
      t.b = order[j];
      for (const auto& [k, ra] : rows[order[i]]) {
        const auto it = rows[order[j]].find(k);
        if (it == rows[order[j]].end() || !ra.completed || !it->second.completed) continue;
        if (ra.apex_forward && !it->second.apex_forward) ++t.only_a;
        if (!ra.apex_forward && it->second.apex_forward) ++t.only_b;
      }
      t.p = stats::mcnemarExactP(t.only_a, t.only_b);
      out.pairs.push_back(t);
    }
  }
  return out;
}

std::string summaryJson(const CampaignSummary& s) {
  std::string j = "{\n  \"cases\": " + std::to_string(s.cases) + ",\n  \"strategies\": [\n";
  for (size_t i = 0; i < s.strategies.size(); ++i) {
    const StrategySummary& t = s.strategies[i];
    j += "    {\"strategy\": \"" + t.strategy + "\", \"n\": " + std::to_string(t.n) + ", \"failed\": " +
         std::to_string(t.failed) + ", \"apex_forward_cases\": " + std::to_string(t.below_90) +
         ", \"apex_forward_ci95_pct\": [" + jsonNumber(100 * t.below_90_ci.lo) + ", " + jsonNumber(100 * t.below_90_ci.hi) +
         "]" + ", \"min_alpha_total_percentiles_deg\": {\"0.135\": " + jsonNumber(t.p0135) + ", \"1\": " + jsonNumber(t.p1) + ", \"5\": " +
         jsonNumber(t.p5) + ", \"50\": " + jsonNumber(t.p50) + "}" + ", \"alpha_at_bag_extraction_deg\": {\"mean\": " +
         jsonNumber(t.alpha_bag.mean) + ", \"std\": " + jsonNumber(t.alpha_bag.stddev) + "}" +
         ", \"beta_at_bag_extraction_deg\": {\"mean\": " + jsonNumber(t.beta_bag.mean) +
         ", \"std\": " + jsonNumber(t.beta_bag.stddev) +
         "}";
    if (t.has_contact) {
      std::string zones = "{";
      for (const auto& [z, n] : t.contact_zones) zones += (zones.size() > 1 ? ", " : "") + jsonQuoted(z) + ": " + std::to_string(n);
      j += ", \"riser_contact\": " + std::to_string(t.riser_contact) + ", \"contact_zones\": " + zones + "}" +
           ", \"peak_contact_force_N\": " + jsonNumber(t.peak_contact_force_N) + ", \"riser_damage_J\": {\"mean\": " +
           jsonNumber(t.riser_damage.mean) + ", \"max\": " + jsonNumber(t.max_riser_damage_J) + "}";
    }
    if (t.has_landing) {
      const stats::MeanCovariance2& c = t.landing_point_m;
      const stats::Ellipse& e = t.landing_ellipse_m;
      j += ", \"landing\": {\"landed\": " + std::to_string(t.landed) +
           ", \"vertical_speed_mps\": " + percentilesJson(t.vertical_speed_mps) +
           ", \"horizontal_speed_mps\": " + percentilesJson(t.horizontal_speed_mps) + ", \"mean_m\": [" +
           jsonNumber(c.mean_x) + ", " + jsonNumber(c.mean_y) + "], \"covariance_m2\": [[" + jsonNumber(c.xx) + ", " +
           jsonNumber(c.xy) + "], [" + jsonNumber(c.xy) + ", " + jsonNumber(c.yy) +
           "]], \"ellipse_3sigma\": {\"semi_major_m\": " + jsonNumber(e.semi_major) + ", \"semi_minor_m\": " +
           jsonNumber(e.semi_minor) + ", \"orientation_deg\": " + jsonNumber(e.orientation_deg) + "}}";
    }
    j += std::string("}") + (i + 1 < s.strategies.size() ? ",\n" : "\n");
  }
  j += "  ],\n  \"mcnemar\": [\n";
  for (size_t i = 0; i < s.pairs.size(); ++i) {
    const PairedTest& p = s.pairs[i];
    j += "    {\"a\": \"" + p.a + "\", \"b\": \"" + p.b + "\", \"only_a_apex_forward\": " + std::to_string(p.only_a) +
         ", \"only_b_apex_forward\": " + std::to_string(p.only_b) + ", \"p_exact\": " + jsonNumber(p.p) + "}" +
         (i + 1 < s.pairs.size() ? ",\n" : "\n");
  }
  return j + "  ]\n}\n";
}

void printSummary(const CampaignSummary& s, std::ostream& out) {
  char line[256];
  out << "campaign: " << s.cases << " cases\n";
  // The interval of the share below 90 deg in percent, beside its count (Clopper-Pearson, 95 %).
  std::snprintf(line, sizeof line, "  %-10s %6s %6s %9s %17s %8s %8s %8s %8s %14s %14s\n", "strategy", "N", "failed",
                "<90 deg", "95% CI (%)", "p0.135", "p1", "p5", "p50", "alpha_bag", "beta_bag");
  out << line;
  for (const StrategySummary& t : s.strategies) {
    std::snprintf(line, sizeof line,
                  "  %-10s %6ld %6ld %9ld   [%5.2f, %5.2f] %8.2f %8.2f %8.2f %8.2f %6.1f +- %4.1f %6.1f +- %4.1f\n",
                  t.strategy.c_str(), t.n, t.failed, t.below_90, 100 * t.below_90_ci.lo, 100 * t.below_90_ci.hi, t.p0135, t.p1,
                  t.p5, t.p50, t.alpha_bag.mean, t.alpha_bag.stddev, t.beta_bag.mean, t.beta_bag.stddev);
    out << line;
  }
  const bool landing = std::any_of(s.strategies.begin(), s.strategies.end(), [](const StrategySummary& t) { return t.has_landing; });
  if (landing) {
    std::snprintf(line, sizeof line, "  %-10s %6s  %-27s  %-20s  %-18s %s\n", "landing", "landed",
                  "down m/s p1/p50/p99/max", "horiz m/s p50/p99/max", "mean E, N (m)",
                  "3-sigma ellipse: semi-axes (m), major axis (deg from East to North)");
    out << line;
    for (const StrategySummary& t : s.strategies) {
      const LandingPercentiles& v = t.vertical_speed_mps;
      const LandingPercentiles& h = t.horizontal_speed_mps;
      const stats::Ellipse& e = t.landing_ellipse_m;
      std::snprintf(line, sizeof line,
                    "  %-10s %6ld  %6.2f %6.2f %6.2f %6.2f  %6.2f %6.2f %6.2f  (%7.0f, %7.0f)  %6.0f x %6.0f at %6.1f deg\n",
                    t.strategy.c_str(), t.landed, v.p1, v.p50, v.p99, v.max, h.p50, h.p99, h.max, t.landing_point_m.mean_x,
                    t.landing_point_m.mean_y, e.semi_major, e.semi_minor, e.orientation_deg);
      out << line;
    }
  }
  for (const PairedTest& p : s.pairs) {
    std::snprintf(line, sizeof line, "  McNemar %-10s vs %-10s only-first %4ld  only-second %4ld  p = %.4g\n", p.a.c_str(),
                  p.b.c_str(), p.only_a, p.only_b, p.p);
    out << line;
  }
}

}  // namespace chutesim::mc
