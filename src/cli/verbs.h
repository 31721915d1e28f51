#pragma once
// The verbs of `chutesim`. Each is its table (VerbSpec: operands, options, help) and the function
// that runs on the arguments parsed by that table (main.cpp parses them and answers --help).
#include <vector>

#include "cli/arguments.h"

namespace chutesim::cli {

struct Verb {
  const VerbSpec* spec;
  int (*run)(const Arguments& args);  // returns the exit code
};

extern const VerbSpec kRunVerb, kInfoVerb, kValidateVerb, kMcVerb, kMergeVerb, kRenderVerb, kStressVerb, kPlotVerb,
    kPredictVerb, kBenchVerb, kCompletionVerb, kManVerb;

// Every verb, in the order `chutesim --help` lists them (verb_table.cpp).
const std::vector<Verb>& verbTable();

int verbRun(const Arguments& args);
int verbInfo(const Arguments& args);
int verbValidate(const Arguments& args);
int verbBench(const Arguments& args);
int verbPredict(const Arguments& args);
int verbMc(const Arguments& args);
int verbMerge(const Arguments& args);
int verbPlot(const Arguments& args);
int verbRender(const Arguments& args);
int verbStress(const Arguments& args);
int verbCompletion(const Arguments& args);
int verbMan(const Arguments& args);

}  // namespace chutesim::cli
