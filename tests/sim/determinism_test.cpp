// Determinism contract (docs/verification.md): the same scene and seed give a byte-identical timeseries.csv.
#include <doctest/doctest.h>

#include <string>

#include "scene_fixture.h"
#include "core/number_format.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {
// Collects the CSV text exactly as the file writer would format it.
class TextSink : public TimeseriesSink {
 public:
  std::string text;
  void columns(const std::vector<std::string>& names) override {
    for (const std::string& n : names) text += n + ",";
    text += "\n";
  }
  void row(const std::vector<double>& values, std::string_view phase) override {
    text += phase;
    for (double v : values) {
      text += ',';
      appendNumber(text, v);
    }
    text += '\n';
  }
};

std::string runText(const Model& model, std::uint64_t seed) {
  TextSink sink;
  RunOptions options;
  options.seed = seed;
  options.sink = &sink;
  Simulation(model, options).run();
  return sink.text;
}
}  // namespace

TEST_CASE("determinism: same scene and seed give identical bytes; another seed differs") {
  // The shipped drogue-failure scene has wind and light turbulence, so the seed matters.
  const Model model = buildModel(test::shippedScene("drogue_failure.xml"));
  const std::string a = runText(model, 7);
  const std::string b = runText(model, 7);
  REQUIRE(a.size() > 100000);
  CHECK(a == b);
  CHECK(runText(model, 8) != a);
}
