// chutesim: capsule parachute deployment sandbox. Dispatches to the verbs; every input error ends
// as one line on stderr and exit code 2, a numerical fault as exit code 3.
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/data_folder.h"
#include "cli/suggestion.h"
#include "cli/verbs.h"
#include "core/folder_lock.h"
#include "core/input_error.h"
#include "core/quoted_input.h"
#include "chutesim/version.h"

namespace {

using chutesim::cli::Verb;
using chutesim::cli::verbTable;

void usage(std::ostream& out) {
  out << "usage: chutesim VERB [ARGS] (chutesim VERB --help for each)\n\nverbs:\n";
  for (const Verb& v : verbTable()) {
    const std::string& name = v.spec->name;
    out << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') << v.spec->summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? chutesim::kExitInputError : 0;
  }
  if (std::string(argv[1]) == "--version") {
    const chutesim::cli::DataFolder data = chutesim::cli::locateDataFolder();
    std::cout << "chutesim " << CHUTESIM_VERSION << "\n"
              << "data: " << (data.path.empty() ? "not found in " + data.searched + " (set CHUTESIM_DATA_DIR)"
                                                : data.path + " (" + data.origin + ")")
              << "\n";
    return 0;
  }
  const std::string verb = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const Verb& v : verbTable()) {
    if (verb != v.spec->name) continue;
    try {
      const std::optional<chutesim::cli::Arguments> parsed = chutesim::cli::parseVerb(args, *v.spec);
      return parsed ? v.run(*parsed) : 0;  // nothing parsed: --help was answered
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
  std::vector<std::string> verbs;
  for (const Verb& v : verbTable()) verbs.push_back(v.spec->name);
  const std::string near = chutesim::cli::nearestName(verb, verbs);
  if (!near.empty()) {
    std::cerr << "chutesim: unknown verb " << chutesim::quotedInput(verb) << " (did you mean '" << near << "'?)\n";
    return chutesim::kExitInputError;
  }
  std::cerr << "chutesim: unknown verb " << chutesim::quotedInput(verb) << "\n";
  usage(std::cerr);
  return chutesim::kExitInputError;
}
