#include "mc/campaign.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "core/input_error.h"
#include "core/number_format.h"
#include "core/output_file.h"
#include "core/quoted_input.h"
#include "core/splitmix64.h"
#include "mc/campaign_files.h"
#include "mc/campaign_manifest.h"
#include "mc/dispersion.h"
#include "mc/worker_pool.h"
#include "chutesim/sdr/strategy_names.h"
#include "sim/model.h"
#include "sim/oracle.h"
#include "sim/simulation.h"

namespace chutesim::mc {

std::uint64_t caseSeed(std::uint64_t seed, std::uint64_t case_index) {
  // splitmix64 finaliser of a combination: distinct, well-mixed seeds per case.
  return splitMix64Finalise(seed * kSplitMix64Gamma + case_index + 0x632BE59BD9B4E019ULL);
}

namespace {

// One finished (case, strategy): its row of cases.csv, or a failure.
struct Finished {
  long case_index = 0;
  std::string strategy;
  std::string row;           // cases.csv line without the newline
  std::string failure;       // failures.csv line, empty if none
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The shared ride: the case's ride under the drogues is flown once for all its pending strategies
// and branched at window open (sim/simulation.h), bit-identical to straight runs. The oracle tries
// its grid from the same ride and flies its best release in full. A row's wall time is its branch's
// plus an equal share of the ride's.
struct FlownCase {
  std::vector<Finished> rows;
  long long steps_flown = 0;
  long long steps_straight = 0;
};

FlownCase flyCase(const Model& model, long case_index, std::uint64_t seed, const std::vector<std::string>& pending,
                  const std::vector<DrawnValue>& drawn, const CampaignOptions& options,
                  const std::vector<std::string>& riser_labels) {
  const auto ride_start = std::chrono::steady_clock::now();
  RunOptions ride_options;
  ride_options.seed = seed;
  ride_options.ride = true;
  for (const std::string& s : pending) {
    if (s != "oracle") ride_options.ride_strategies.push_back(s);
  }
  Simulation ride(model, ride_options);
  ride.runToBranch();
  const double ride_share = secondsSince(ride_start) / static_cast<double>(pending.size());

  FlownCase out;
  out.steps_flown = ride.tick();
  for (const std::string& strategy : pending) {
    const auto start = std::chrono::steady_clock::now();
    CaseResult r;
    if (strategy == "oracle") {
      const OracleResult o = runOracle(ride, model.scene.sequence.window.length_s, options.oracle_grid_s);
      r = ride.branchScheduled(std::max(o.best_offset_s, 0.0)).run();
    } else {
      r = ride.branch(strategy).run();
    }
    Finished f;
    f.case_index = case_index;
    f.strategy = strategy;
    f.row = casesRow(case_index, strategy, seed, drawn, r, riser_labels, ride_share + secondsSince(start),
                     caseColumns(model.scene));
    if (r.outcome != Outcome::kCompleted) f.failure = failureRow(case_index, strategy, seed, r.diagnostic);
    out.rows.push_back(std::move(f));
    out.steps_flown += r.steps - ride.tick();
    out.steps_straight += r.steps;
  }
  return out;
}

}  // namespace

CampaignReport runCampaign(const ScenarioSpec& nominal, const CampaignOptions& options,
                           const std::function<void(long, long)>& progress) {
  namespace fs = std::filesystem;
  CampaignReport report;
  fs::create_directories(options.out_dir);
  const std::string cases_path = (fs::path(options.out_dir) / "cases.csv").string();
  const std::string failures_path = (fs::path(options.out_dir) / "failures.csv").string();
  const std::vector<std::string> riser_labels = riserLabels(nominal);
  const std::string header = casesHeader(nominal, riser_labels);

  const CampaignManifest manifest = campaignManifest(nominal, options.seed, options.cases, options.strategies,
                                                     options.shard_index, options.shard_count, options.oracle_grid_s);
  const std::string manifest_path = (fs::path(options.out_dir) / "campaign.json").string();

  // Resume: what is already finished is kept and skipped; a torn last line (kill -9 mid-write) is cut.
  std::set<std::pair<long, std::string>> done;
  if (options.resume && fs::exists(cases_path)) {
    const std::string differs = manifestDifference(readManifest(manifest_path), manifest, true);
    if (!differs.empty()) throw std::runtime_error("--resume: " + options.out_dir + " holds another campaign (" + differs + ")");
    done = finishedRows(cases_path, header, options.cases, [&options](const CsvReader& row) {
      checkShardRow(row, row.integer(0, 0, options.cases - 1), options.shard_index, options.shard_count);
      if (!sdr::isStrategyName(row.field(1))) throw InputError(row.at(1), "unknown strategy " + quotedInput(row.field(1)));
    });
    keepFinishedRows(failures_path, kFailuresHeader, "failures file", done);
    report.rows_resumed = static_cast<long>(done.size());
  } else {
    writeAtomically(cases_path, header + "\n");
    writeAtomically(failures_path, std::string(kFailuresHeader) + "\n");
    writeManifest(manifest, manifest_path);
  }
  OutputFile cases(cases_path, OutputFile::Mode::kAppend);
  OutputFile failures(failures_path, OutputFile::Mode::kAppend);

  std::vector<long> mine;  // this shard's cases: index mod N == K
  for (long i = 0; i < options.cases; ++i) {
    if (i % options.shard_count == options.shard_index) mine.push_back(i);
  }
  report.cases_in_shard = static_cast<long>(mine.size());
  const long total_rows = report.cases_in_shard * static_cast<long>(options.strategies.size());

  // Read-only nominal tables, loaded once; every case re-derives only what its dispersions change.
  const Model nominal_model = buildModel(nominal);
  std::mutex io;
  std::atomic<size_t> next{0};
  long finished_rows = report.rows_resumed;
  const auto worker = [&](const std::atomic<bool>& stop) {
    for (size_t k = next++; k < mine.size() && !stop; k = next++) {
      const long case_index = mine[k];
      std::vector<std::string> pending;
      for (const std::string& s : options.strategies) {
        if (!done.count({case_index, s})) pending.push_back(s);
      }
      if (pending.empty()) continue;
      const std::uint64_t seed = caseSeed(options.seed, static_cast<std::uint64_t>(case_index));
      std::vector<Finished> results;
      long long steps_flown = 0, steps_straight = 0;
      std::vector<DrawnValue> drawn;
      try {
        const ScenarioSpec dispersed = disperse(nominal, options.seed, static_cast<std::uint64_t>(case_index), &drawn);
        const Model model = buildModel(dispersed, &nominal_model.aero, nominal_model.capsule_contact);
        FlownCase flown = flyCase(model, case_index, seed, pending, drawn, options, riser_labels);
        results = std::move(flown.rows);
        steps_flown = flown.steps_flown;
        steps_straight = flown.steps_straight;
      } catch (const std::exception& e) {
        // A dispersed case that cannot be built (e.g. a negative mass drawn) fails; the campaign goes on.
        // Its row keeps the header's width: the values not drawn are NaN.
        for (size_t d = drawn.size(); d < nominal.dispersions.size(); ++d) {
          drawn.push_back(DrawnValue{nominal.dispersions[d].path, std::numeric_limits<double>::quiet_NaN()});
        }
        for (const std::string& s : pending) {
          Finished f;
          f.case_index = case_index;
          f.strategy = s;
          CaseResult failed;
          failed.outcome = Outcome::kNumericFault;
          failed.diagnostic = e.what();
          f.row = casesRow(case_index, s, seed, drawn, failed, riser_labels, 0.0, caseColumns(nominal));
          f.failure = failureRow(case_index, s, seed, e.what());
          results.push_back(f);
        }
      }
      const std::lock_guard<std::mutex> lock(io);
      if (stop) return;  // another worker's write failed: nothing more is written
      report.steps_flown += steps_flown;
      report.steps_straight += steps_straight;
      for (const Finished& f : results) {
        // Each row is on disk before the next is counted (a torn tail is cut on resume).
        cases.write(f.row + "\n");
        cases.flush();
        if (!f.failure.empty()) {
          failures.write(f.failure + "\n");
          failures.flush();
          ++report.failures;
        }
        ++report.rows_written;
        ++finished_rows;
      }
      if (progress) progress(finished_rows, total_rows);
    }
  };
  runWorkers(options.threads, worker);
  cases.close();
  failures.close();
  return report;
}

}  // namespace chutesim::mc
