// The verbs of `chutesim`, each its table and its function.
#include "cli/verbs.h"

namespace chutesim::cli {

const std::vector<Verb>& verbTable() {
  static const std::vector<Verb> verbs = {
      {&kRunVerb, verbRun},         {&kInfoVerb, verbInfo},       {&kValidateVerb, verbValidate},
      {&kMcVerb, verbMc},           {&kMergeVerb, verbMerge},     {&kRenderVerb, verbRender},
      {&kStressVerb, verbStress},   {&kPlotVerb, verbPlot},       {&kPredictVerb, verbPredict},
      {&kBenchVerb, verbBench},     {&kCompletionVerb, verbCompletion}, {&kManVerb, verbMan},
  };
  return verbs;
}

}  // namespace chutesim::cli
