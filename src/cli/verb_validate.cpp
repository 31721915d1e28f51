// chutesim validate SCENE...
#include <iostream>

#include "cli/arguments.h"
#include "cli/verbs.h"
#include "core/input_error.h"
#include "scene/scenario_reader.h"
#include "sim/model.h"

namespace chutesim::cli {

const VerbSpec kValidateVerb{
    "validate", "check a scene and its assets and say what is wrong",
    "SCENE", Operands::kOneOrMore,
    {},
    "Reads each scene with its includes, checks every element, attribute, unit and range, and\n"
    "loads its aero tables and mesh. Prints 'ok' or the first error as file:line: <element>: ...\n",
    {},
    {"chutesim validate scenes/nominal.xml scenes/drogue_failure.xml"}};

int verbValidate(const Arguments& a) {
  int status = 0;
  for (const std::string& path : a.positional()) {
    try {
      buildModel(readScenario(path));
      std::cout << path << ": ok\n";
    } catch (const InputError& e) {
      std::cerr << "chutesim: " << e.what() << "\n";
      status = kExitInputError;
    }
  }
  return status;
}

}  // namespace chutesim::cli
