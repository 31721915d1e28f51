// chutesim predict SCENE --alpha DEG --beta DEG --rates P,Q,R --qbar PA --vinf MPS --window S [--curve FILE]

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "cli/arguments.h"
#include "cli/verbs.h"
#include "core/json_string.h"
#include "core/number_format.h"
#include "core/output_file.h"
#include "core/quoted_input.h"
#include "scene/scenario_reader.h"
#include "chutesim/sdr/predictor_strategy.h"
#include "sim/flight_software.h"
#include "sim/model.h"

namespace chutesim::cli {
namespace {

double parseNumber(const std::string& text, const std::string& option) {
  double out = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(out)) {
    throw UsageError{"option --" + option + " wants a number, got " + quotedInput(text)};
  }
  return out;
}

double required(const Arguments& a, const std::string& option) {
  const auto v = a.value(option);
  if (!v) throw UsageError{"needs --" + option};
  return parseNumber(*v, option);
}

// "P,Q,R" in deg/s.
Vec3 rates(const Arguments& a) {
  const auto v = a.value("rates");
  if (!v) throw UsageError{"needs --rates P,Q,R"};
  Vec3 out;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = v->find(',', start);
    if ((i < 2) != (comma != std::string::npos)) throw UsageError{"--rates wants three numbers P,Q,R in deg/s"};
    out[i] = parseNumber(v->substr(start, i < 2 ? comma - start : std::string::npos), "rates");
    start = comma + 1;
  }
  return out;
}

void collect(void* context, const sdr::PredictedPoint& point) {
  static_cast<std::vector<sdr::PredictedPoint>*>(context)->push_back(point);
}



}  // namespace

const VerbSpec kPredictVerb{
    "predict", "run the numeric predictor once from a given state (checks a decision by hand)",
    "SCENE", Operands::kOne,
    {
        {"alpha", "DEG", "angle of attack, deg", false, true},
        {"beta", "DEG", "sideslip, deg", false, true},
        {"rates", "P,Q,R", "body rates, deg/s", false, true},
        {"qbar", "PA", "dynamic pressure, Pa", false, true},
        {"vinf", "MPS", "freestream speed, m/s", false, true},
        {"window", "S", "time left in the release window, s", false, true},
        {"curve", "FILE", "write the predicted trajectory as CSV to this file"},
    },
    "Runs the numeric predictor once from that navigated state with the scene's vehicle (the\n"
    "parameters the flight software would get) and prints one JSON object: t_go_s,\n"
    "energy_now_J, energy_min_J, steps. --curve writes t_s, alpha_deg, beta_deg, p_dps, q_dps,\n"
    "r_dps, energy_J along the prediction (t_s from the release command).\n",
    {},
    {"chutesim predict scenes/drogue_failure.xml --alpha 150 --beta 0 --rates 0,10,0 --qbar 2300 --vinf 65 --window 5"}};

int verbPredict(const Arguments& a) {
  const Model model = buildModel(readScenario(a.positional()[0]));
  const sdr::PredictorParams params = predictorParams(model);
  const Vec3 w = rates(a) * kDegToRad;
  sdr::RotState start;
  start.alpha = required(a, "alpha") * kDegToRad;
  start.beta = required(a, "beta") * kDegToRad;
  start.wx = w.x();
  start.wy = w.y();
  start.wz = w.z();
  const double qbar = required(a, "qbar"), vinf = required(a, "vinf"), window = required(a, "window");
  if (!(qbar >= 0) || !(vinf > 0) || !(window >= 0)) throw UsageError{"--qbar >= 0, --vinf > 0 and --window >= 0"};
  std::vector<sdr::PredictedPoint> curve;
  const sdr::Prediction p = sdr::predict(params, start, qbar, vinf, window, a.has("curve") ? &collect : nullptr, &curve);
  // JSON has no NaN: a prediction that is not finite (inputs far outside any flight) is refused.
  if (!std::isfinite(p.t_go_s) || !std::isfinite(p.energy_now_J) || !std::isfinite(p.energy_min_J)) {
    throw std::runtime_error("the prediction is not finite from these inputs (energy_now_J " + formatNumber(p.energy_now_J) +
                             "): rates, --qbar or --vinf far outside any flight");
  }
  std::cout << "{\"t_go_s\": " << jsonNumber(p.t_go_s) << ", \"energy_now_J\": " << jsonNumber(p.energy_now_J)
            << ", \"energy_min_J\": " << jsonNumber(p.energy_min_J) << ", \"steps\": " << p.steps
            << ", \"hit_limit\": " << (p.hit_limit ? "true" : "false") << "}\n";
  if (const auto file = a.value("curve")) {
    std::ostringstream out;
    out << "t_s,alpha_deg,beta_deg,p_dps,q_dps,r_dps,energy_J\n";
    for (const sdr::PredictedPoint& pt : curve) {
      out << formatNumber(pt.t_s) << ',' << formatNumber(pt.state.alpha * kRadToDeg) << ','
          << formatNumber(pt.state.beta * kRadToDeg) << ',' << formatNumber(pt.state.wx * kRadToDeg) << ','
          << formatNumber(pt.state.wy * kRadToDeg) << ',' << formatNumber(pt.state.wz * kRadToDeg) << ','
          << formatNumber(pt.energy_J) << '\n';
    }
    writeAtomically(*file, out.str());
  }
  return 0;
}

}  // namespace chutesim::cli
