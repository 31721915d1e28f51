#pragma once
// The verbs of `chutesim`. Each takes its arguments (after the verb) and returns the exit code.
#include <string>
#include <vector>

namespace chutesim::cli {

using Args = std::vector<std::string>;

int verbRun(const Args& args);
int verbInfo(const Args& args);
int verbValidate(const Args& args);
int verbBench(const Args& args);
int verbPredict(const Args& args);
int verbMc(const Args& args);
int verbMerge(const Args& args);
int verbPlot(const Args& args);
int verbRender(const Args& args);
int verbStress(const Args& args);

}  // namespace chutesim::cli
