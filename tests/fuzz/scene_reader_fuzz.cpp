// libFuzzer target: arbitrary bytes as a scene file, through the reader and the validator.
// Any InputError is a correct answer; anything else (another exception, a sanitizer report, a
// hang, a crash) is a finding. Run from the repository root so that includes and assets of the
// seed scenes resolve (tools/fuzz.sh does).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/input_error.h"
#include "core/log.h"
#include "scene/scenario_reader.h"

namespace {
void quiet(const std::string&) {}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  chutesim::setWarningSink(&quiet);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)chutesim::readScenarioText(text, "scenes/fuzz_input.xml");
  } catch (const chutesim::InputError&) {
  }
  return 0;
}
