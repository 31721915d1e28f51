#pragma once
// The files a run leaves in its output folder besides timeseries.csv: events.csv and summary.json,
// and the summary table printed for a person.
#include <ostream>
#include <string>

#include "sim/case_result.h"
#include "sim/model.h"
#include "sim/oracle.h"
#include "sim/simulation.h"

namespace chutesim {

// Whether the run's summary and table carry the landing: with end = splashdown (null when it did
// not land), and for any run that landed.
bool landingReported(const CaseResult& result, const Model& model);

void writeEventsCsv(const CaseResult& result, const std::string& path);
// summary.json: the case record. Keys carry their units.
std::string summaryJson(const CaseResult& result, const Model& model);
void writeSummaryJson(const CaseResult& result, const Model& model, const std::string& path);
// contacts.csv: one row per contact interval of a riser line's node on a zone of the capsule.
void writeContactsCsv(const CaseResult& result, const std::string& path);
// oracle.csv: one row per release time tried.
void writeOracleCsv(const OracleResult& oracle, const std::string& path);
void printSummaryTable(const CaseResult& result, const Model& model, std::ostream& out);

// Flies one case with its rows into `sink` (the oracle's best release flown again when
// options.release_offset_s says where it is; its result then names the oracle).
CaseResult flyInto(const Model& model, RunOptions options, TimeseriesSink& sink);

// Flies one case with its time history recorded, and leaves timeseries.csv, events.csv,
// summary.json and sdr_parameters.txt (sim/flight_software_file.h) in `dir` (created). `rows` (optional) gets the number of time-history rows.
CaseResult flyRecorded(const Model& model, RunOptions options, const std::string& dir, long* rows = nullptr);

}  // namespace chutesim
