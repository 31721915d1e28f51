// chutesim: capsule parachute deployment sandbox. Dispatches to the verbs; every input error ends
// as one line on stderr and exit code 2, a numerical fault as exit code 3.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/verbs.h"
#include "core/folder_lock.h"
#include "core/input_error.h"

namespace {

struct Verb {
  const char* name;
  int (*fn)(const chutesim::cli::Args&);
  const char* summary;
};

constexpr Verb kVerbs[] = {
    {"run", chutesim::cli::verbRun, "fly one case of a scene and write its time history, events and summary"},
    {"info", chutesim::cli::verbInfo, "print quantities derived from a scene: trim, hang angle, descent, periods"},
    {"validate", chutesim::cli::verbValidate, "check a scene and its assets and say what is wrong"},
    {"mc", chutesim::cli::verbMc, "fly a Monte Carlo campaign: dispersed cases x strategies, paired"},
    {"merge", chutesim::cli::verbMerge, "merge the folders of campaign shards, checking every case is there once"},
    {"render", chutesim::cli::verbRender, "render a case (or two strategies side by side) to an MP4 video, offscreen"},
    {"stress", chutesim::cli::verbStress, "sweep attitudes and rates at an event with riser lines: where and how hard risers touch"},
    {"plot", chutesim::cli::verbPlot, "draw a campaign's figures and write its report.md"},
    {"predict", chutesim::cli::verbPredict, "run the numeric predictor once from a given state (checks a decision by hand)"},
    {"bench", chutesim::cli::verbBench, "measure the cost per physics step and the real-time factor"},
};

void usage(std::ostream& out) {
  out << "usage: chutesim VERB [ARGS] (chutesim VERB --help for each)\n\nverbs:\n";
  for (const Verb& v : kVerbs) out << "  " << v.name << std::string(10 - std::strlen(v.name), ' ') << v.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? chutesim::kExitInputError : 0;
  }
  if (std::string(argv[1]) == "--version") {
    std::cout << "chutesim " << CHUTESIM_VERSION << "\n";
    return 0;
  }
  const std::string verb = argv[1];
  const chutesim::cli::Args args(argv + 2, argv + argc);
  for (const Verb& v : kVerbs) {
    if (verb != v.name) continue;
    try {
      return v.fn(args);
    } catch (const chutesim::InputError& e) {
      std::cerr << "chutesim: " << e.what() << "\n";
      return chutesim::kExitInputError;
    } catch (const chutesim::FolderBusy& e) {
      std::cerr << "chutesim " << verb << ": " << e.what() << "\n";
      return chutesim::kExitInputError;
    } catch (const chutesim::cli::UsageError& e) {
      std::cerr << "chutesim " << verb << ": " << e.message << " (see chutesim " << verb << " --help)\n";
      return chutesim::kExitInputError;
    } catch (const std::exception& e) {
      std::cerr << "chutesim " << verb << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "chutesim: unknown verb '" << verb << "'\n";
  usage(std::cerr);
  return chutesim::kExitInputError;
}
