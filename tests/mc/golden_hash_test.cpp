// Golden hashes (Box2D's test_determinism idea): the SHA-256 of what three reference cases fly, and
// of a small campaign's rows, committed in tests/mc/data/golden_hashes.txt. The same bits must come
// out of the Release and the sanitizer builds (different optimisation, same IEEE arithmetic: the
// build has no FMA contraction and no fast-math, CMakeLists.txt) and of 1 and 2 worker threads.
// A change that moves the physics on purpose regenerates the file, with its reason in the commit:
//   CHUTESIM_UPDATE_GOLDEN=1 ./build/tests/test_mc -tc="golden*"
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/csv_reader.h"
#include "core/number_format.h"
#include "core/sha256.h"
#include "mc/campaign.h"
#include "mc/dispersion.h"
#include "scene/scenario_reader.h"
#include "sim/model.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {

const std::string kGoldenFile = std::string(CHUTESIM_SOURCE_DIR) + "/tests/mc/data/golden_hashes.txt";

std::string scenePath(const std::string& relative) { return std::string(CHUTESIM_SOURCE_DIR) + "/scenes/" + relative; }

// Every recorded row as the CSV writer formats numbers (round trip), then the event log and the
// case record's figures: what a run leaves behind, to the bit.
class HashingSink : public TimeseriesSink {
 public:
  Sha256 hash;
  void columns(const std::vector<std::string>& names) override {
    for (const std::string& n : names) hash.update(n).update(",");
    hash.update("\n");
  }
  void row(const std::vector<double>& values, std::string_view phase) override {
    m_text.assign(phase);
    for (double v : values) {
      m_text += ',';
      appendNumber(m_text, v);
    }
    m_text += '\n';
    hash.update(m_text);
  }

 private:
  std::string m_text;
};

std::string number(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

std::string flownHash(const ScenarioSpec& scene, std::uint64_t seed) {
  const Model model = buildModel(scene);
  HashingSink sink;
  RunOptions options;
  options.seed = seed;
  options.sink = &sink;
  const CaseResult r = Simulation(model, options).run();
  for (const Event& e : r.events) {
    sink.hash.update(number(e.t_s) + "," + e.name + "," + e.subject + "," + number(e.altitude_m) + "," + e.detail + "\n");
  }
  sink.hash.update(std::string(outcomeName(r.outcome)) + "," + r.release_reason + "," + number(r.release_time_s) + "," +
                   number(r.min_alpha_total_deg) + "," + number(r.end_time_s) + "," + std::to_string(r.steps) + "\n");
  for (const auto& p : r.peak_tension) sink.hash.update(p.name + "," + number(p.tension_N) + "," + number(p.time_s) + "\n");
  return sink.hash.hex();
}

// The rows of cases.csv without the wall time, sorted by (case, strategy) as they come.
std::string campaignHash(int threads) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("chutesim_golden_" + std::to_string(::getpid()) + "_" + std::to_string(threads));
  std::filesystem::remove_all(dir);
  mc::CampaignOptions o;
  o.cases = 3;
  o.seed = 11;
  o.threads = threads;
  o.out_dir = dir.string();
  mc::runCampaign(readScenario(scenePath("campaigns/drogue_failure.xml")), o);
  CsvReader csv((dir / "cases.csv").string(), "cases file");
  REQUIRE(csv.next());
  csv.takeHeader();
  const std::size_t wall = csv.columnOf("wall_time_s");
  std::vector<std::string> rows;
  while (csv.next()) {
    std::string row;
    for (std::size_t i = 0; i < csv.size(); ++i) {
      if (i != wall) row += csv.field(i) + ",";
    }
    rows.push_back(row);
  }
  std::filesystem::remove_all(dir);
  REQUIRE(rows.size() == 3 * o.strategies.size());
  std::sort(rows.begin(), rows.end());
  Sha256 h;
  for (const std::string& r : rows) h.update(r).update("\n");
  return h.hex();
}

std::map<std::string, std::string> readGolden() {
  std::map<std::string, std::string> out;
  std::ifstream in(kGoldenFile);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, hash;
    words >> name >> hash;
    out[name] = hash;
  }
  return out;
}

}  // namespace

TEST_CASE("golden hashes: three reference cases and a campaign on 1 and 2 threads fly the committed bits") {
  std::map<std::string, std::string> now;
  now["nominal_seed_1"] = flownHash(readScenario(scenePath("nominal.xml")), 1);
  // A dispersed campaign case flown by the predictor, as `chutesim run --case 17 --seed 5` flies it.
  {
    ScenarioSpec scene = readScenario(scenePath("campaigns/drogue_failure.xml"));
    scene = mc::disperse(scene, 5, 17, nullptr);
    scene.release.strategy = "predictor";
    now["drogue_failure_case_17_predictor"] = flownHash(scene, mc::caseSeed(5, 17));
  }
  // Riser lines touching the capsule (contact, line drag, the bag paying out).
  now["stress_apex_forward_bag_extraction"] = flownHash(readScenario(scenePath("stress/apex_forward_bag_extraction.xml")), 1);
  const std::string one = campaignHash(1), two = campaignHash(2);
  CHECK(one == two);  // the worker count never changes a row
  now["campaign_drogue_failure_3_cases_seed_11"] = one;

  if (std::getenv("CHUTESIM_UPDATE_GOLDEN") != nullptr) {
    std::ofstream out(kGoldenFile);
    out << "# SHA-256 of what each reference case flies (tests/mc/golden_hash_test.cpp). Regenerate only\n"
           "# when the physics moves on purpose, and say why in the commit.\n";
    for (const auto& [name, hash] : now) out << name << " " << hash << "\n";
    REQUIRE(out.good());
    return;
  }
  const std::map<std::string, std::string> golden = readGolden();
  for (const auto& [name, hash] : now) {
    CAPTURE(name);
    REQUIRE(golden.count(name) == 1);
    CHECK(golden.at(name) == hash);
  }
}
