// The Python module's native part, chutesim._chutesim (pybind11): one case flown in process exactly
// as `chutesim run` flies it (the same scene reader, dispersion, overrides, oracle and executive),
// its rows captured in memory instead of written; and the flight software, built by the factory and
// stepped frame by frame. The package (chutesim/__init__.py) turns these into numpy arrays and dicts.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chutesim/sdr/strategy_factory.h"
#include "chutesim/sdr/strategy_names.h"
#include "chutesim/version.h"
#include "core/input_error.h"
#include "mc/campaign.h"
#include "mc/dispersion.h"
#include "scene/scenario_reader.h"
#include "sim/flight_software.h"
#include "sim/flight_software_file.h"
#include "sim/model.h"
#include "sim/oracle.h"
#include "sim/run_outputs.h"
#include "sim/simulation.h"
#include "sim/timeseries_sink.h"

namespace py = pybind11;
using namespace chutesim;

namespace {

// The rows of a run in memory, one vector per column, in the CSV's order (t_s, phase, ...).
class ColumnSink : public TimeseriesSink {
 public:
  void columns(const std::vector<std::string>& names) override {
    names_ = names;
    values_.assign(names.size(), {});
  }
  void row(const std::vector<double>& values, std::string_view phase) override {
    for (std::size_t i = 0; i < values.size() && i < values_.size(); ++i) values_[i].push_back(values[i]);
    phases_.emplace_back(phase);
  }
  std::vector<std::string> names_;
  std::vector<std::vector<double>> values_;
  std::vector<std::string> phases_;
};

// The scene of one case, as `chutesim run SCENE [--case N] [--seed S] [--strategy X]` prepares it.
struct PreparedCase {
  ScenarioSpec scene;
  std::uint64_t seed;
};

PreparedCase prepare(const std::string& path, const std::optional<std::string>& strategy, std::uint64_t seed,
                     const std::optional<long long>& case_index) {
  PreparedCase p{readScenario(path), seed};
  if (case_index) {
    if (*case_index < 0 || *case_index > 9999999) throw py::value_error("case: must be in [0, 9999999]");
    const auto index = static_cast<unsigned long long>(*case_index);
    p.scene = mc::disperse(p.scene, seed, index, nullptr);
    p.seed = mc::caseSeed(seed, index);
  }
  if (strategy) {
    if (!sdr::isStrategyName(*strategy)) throw py::value_error("strategy: unknown strategy '" + *strategy + "'");
    p.scene.release.strategy = *strategy;
  }
  return p;
}

py::dict runCase(const std::string& path, const std::optional<std::string>& strategy, std::uint64_t seed,
                 const std::optional<long long>& case_index) {
  PreparedCase p = prepare(path, strategy, seed, case_index);
  ColumnSink sink;
  CaseResult result;
  std::string summary, parameters;
  {
    py::gil_scoped_release unlocked;  // the flight holds no Python object
    const Model model = buildModel(p.scene);
    RunOptions options;
    options.seed = p.seed;
    if (model.scene.release.strategy == "oracle") {
      const OracleResult oracle = runOracle(model, options.seed, model.scene.release.oracle_grid_s);
      if (oracle.best < 0) throw std::runtime_error("oracle: no trial completed");
      options.release_offset_s = oracle.best_offset_s;
    }
    result = flyInto(model, options, sink);
    summary = summaryJson(result, model);
    parameters = flightSoftwareText(flightSoftwareData(model), model.scene.release.strategy);
  }
  py::list names;
  py::dict columns;
  for (std::size_t i = 0; i < sink.names_.size(); ++i) {
    names.append(sink.names_[i]);
    const std::vector<double>& v = sink.values_[i];
    columns[py::str(sink.names_[i])] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
  }
  py::list events;
  for (const Event& e : result.events) {
    py::dict d;
    d["t_s"] = e.t_s;
    d["event"] = e.name;
    d["subject"] = e.subject;
    d["alt_m"] = e.altitude_m;
    d["detail"] = e.detail;
    events.append(d);
  }
  py::dict out;
  out["names"] = names;
  out["columns"] = columns;
  out["phase"] = sink.phases_;
  out["events"] = events;
  out["summary_json"] = summary;
  out["sdr_parameters"] = parameters;
  out["outcome"] = outcomeName(result.outcome);
  out["diagnostic"] = result.diagnostic;
  return out;
}

// A strategy and the storage of its parameters (the factory copies the tables, so the vectors only
// live through construction).
class PyStrategy {
 public:
  PyStrategy(const std::string& name, const py::dict& vehicle, const py::dict& settings) {
    chutesim_sdr_vehicle v{};
    sdr::ReleaseSettings s;
    std::vector<double> tables[6];
    readVehicle(vehicle, v, tables);
    readSettings(settings, s);
    build(name, v, s);
  }

  py::dict step(const sdr::NavState& nav) {
    const sdr::Decision d = m_strategy->step(nav);
    return decisionDict(d);
  }
  void reset() { m_strategy->reset(); }
  std::string name() const { return m_strategy->name(); }

 private:
  void build(const std::string& name, const chutesim_sdr_vehicle& v, const chutesim_sdr_settings& s) {
    sdr::BuiltStrategy built = sdr::makeStrategy(name, v, s);
    if (!built.status.ok()) {
      throw py::value_error(std::string(built.status.bad_field) + ": " + chutesim_sdr_status_name(built.status.status));
    }
    m_strategy = std::move(built.strategy);
  }

  static void readTable(const py::handle& value, const std::string& key, std::vector<double>& x,
                        std::vector<double>& y, chutesim_sdr_table& t) {
    const py::tuple pair = value.cast<py::tuple>();
    if (pair.size() != 2) throw py::value_error("vehicle." + key + ": a pair (x_rad, y)");
    x = pair[0].cast<std::vector<double>>();
    y = pair[1].cast<std::vector<double>>();
    if (x.size() != y.size()) throw py::value_error("vehicle." + key + ": x_rad and y differ in length");
    t = chutesim_sdr_table{x.data(), y.data(), static_cast<int32_t>(x.size())};
  }

  // A struct's fields by their C names (chutesim/sdr.h).
  template <class Struct>
  struct Field {
    const char* name;
    double Struct::*number = nullptr;
    int32_t Struct::*integer = nullptr;
  };

  template <class Struct, std::size_t N>
  static bool setField(const Field<Struct> (&fields)[N], Struct& out, const std::string& key, const py::handle& value) {
    for (const Field<Struct>& f : fields) {
      if (key != f.name) continue;
      if (f.number != nullptr) out.*f.number = value.cast<double>();
      else out.*f.integer = value.cast<int32_t>();
      return true;
    }
    return false;
  }

  // The vehicle's fields; one left out is zero (or an empty table), which the factory refuses for a
  // strategy that needs it, naming the field.
  static void readVehicle(const py::dict& d, chutesim_sdr_vehicle& v, std::vector<double> (&tables)[6]) {
    using V = chutesim_sdr_vehicle;
    static const Field<V> kNumbers[] = {
        {"reference_area_m2", &V::reference_area_m2}, {"reference_length_m", &V::reference_length_m},
        {"ixx_kgm2", &V::ixx_kgm2}, {"iyy_kgm2", &V::iyy_kgm2}, {"izz_kgm2", &V::izz_kgm2},
        {"drogue_drag_area_m2", &V::drogue_drag_area_m2}, {"alpha_trim_rad", &V::alpha_trim_rad},
        {"beta_trim_rad", &V::beta_trim_rad}, {"cm_alpha_per_rad", &V::cm_alpha_per_rad},
        {"cn_beta_per_rad", &V::cn_beta_per_rad}};
    static const std::pair<const char*, chutesim_sdr_table V::*> kTables[] = {
        {"cm_alpha", &V::cm_alpha}, {"cn_beta", &V::cn_beta}, {"cmq_alpha_total", &V::cmq_alpha_total}};
    for (const auto& item : d) {
      const std::string key = item.first.cast<std::string>();
      const py::handle value = item.second;
      if (setField(kNumbers, v, key, value)) continue;
      bool table = false;
      for (std::size_t i = 0; i < 3; ++i) {
        if (key != kTables[i].first) continue;
        readTable(value, key, tables[2 * i], tables[2 * i + 1], v.*kTables[i].second);
        table = true;
      }
      if (table) continue;
      if (key != "drogue_attach_arm_m") throw py::key_error("vehicle: unknown field '" + key + "'");
      const std::vector<double> arm = value.cast<std::vector<double>>();
      if (arm.size() != 3) throw py::value_error("vehicle.drogue_attach_arm_m: three numbers");
      for (int i = 0; i < 3; ++i) v.drogue_attach_arm_m[i] = arm[static_cast<std::size_t>(i)];
    }
  }

  static void readSettings(const py::dict& d, chutesim_sdr_settings& s) {
    using S = chutesim_sdr_settings;
    static const Field<S> kFields[] = {
        {"rate_hz", &S::rate_hz}, {"release_latency_s", &S::release_latency_s}, {"trigger_pct", &S::trigger_pct},
        {"pitch_band_pct", &S::pitch_band_pct}, {"pitch_rate_increasing", nullptr, &S::pitch_rate_increasing},
        {"fallback_after_s", &S::fallback_after_s}, {"predictor_step_s", &S::predictor_step_s},
        {"predictor_max_steps", nullptr, &S::predictor_max_steps},
        {"predictor_march_step_s", &S::predictor_march_step_s}, {"free_flight_horizon_s", &S::free_flight_horizon_s},
        {"robust_ride_step_s", &S::robust_ride_step_s}, {"robust_candidate_spacing_s", &S::robust_candidate_spacing_s},
        {"robust_free_step_s", &S::robust_free_step_s}, {"robust_max_candidates", nullptr, &S::robust_max_candidates}};
    for (const auto& item : d) {
      const std::string key = item.first.cast<std::string>();
      if (!setField(kFields, s, key, item.second)) throw py::key_error("settings: unknown setting '" + key + "'");
    }
  }

  static py::object known(bool is_known, double value) { return is_known ? py::cast(value) : py::none(); }

  static py::dict decisionDict(const sdr::Decision& d) {
    const sdr::Telemetry& t = d.telemetry;
    py::dict out;
    out["release"] = d.release;
    out["reason"] = sdr::reasonName(d.reason);
    out["events"] = d.events;
    out["rss_rate_radps"] = t.rss_rate_radps;
    out["rss_pct"] = known(t.rss_pct_known, t.rss_pct);
    out["pitch_pct"] = known(t.pitch_pct_known, t.pitch_pct);
    out["rss_condition"] = t.rss_condition;
    out["pitch_condition"] = t.pitch_condition;
    out["t_go_s"] = known(t.prediction_known || t.t_go_known, t.t_go_s);
    out["energy_now_J"] = known(t.prediction_known, t.energy_now_J);
    out["energy_min_J"] = known(t.prediction_known, t.energy_min_J);
    out["score_now_deg"] = known(t.score_known, t.score_now_deg);
    out["score_best_deg"] = known(t.score_known, t.score_best_deg);
    out["predictor_steps"] = t.predictor_steps;
    return out;
  }

  std::unique_ptr<sdr::Strategy> m_strategy;
};

// sdr_parameters.txt's text for the case a run of SCENE would fly (sim/flight_software_file.h).
std::string sdrParameters(const std::string& path, const std::optional<std::string>& strategy, std::uint64_t seed,
                          const std::optional<long long>& case_index) {
  const PreparedCase p = prepare(path, strategy, seed, case_index);
  const Model model = buildModel(p.scene);
  return flightSoftwareText(flightSoftwareData(model), model.scene.release.strategy);
}

}  // namespace

PYBIND11_MODULE(_chutesim, m) {
  m.doc() = "chutesim's native part: flights in process and the drogue release flight software";
  m.attr("__version__") = CHUTESIM_VERSION;
  // A scene error is the CLI's one-line message (file, line, element) as a ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("_run", &runCase, py::arg("scene"), py::arg("strategy") = py::none(), py::arg("seed") = 1,
        py::arg("case") = py::none());
  m.def("_sdr_parameters", &sdrParameters, py::arg("scene"), py::arg("strategy") = py::none(), py::arg("seed") = 1,
        py::arg("case") = py::none());

  py::class_<sdr::NavState>(m, "_NavState", "One flight-software frame: the navigated state (SI, radians).")
      .def(py::init<>())
      .def_readwrite("t_s", &sdr::NavState::t_s)
      .def_readwrite("altitude_m", &sdr::NavState::altitude_m)
      .def_readwrite("alpha_rad", &sdr::NavState::alpha_rad)
      .def_readwrite("beta_rad", &sdr::NavState::beta_rad)
      .def_readwrite("p_radps", &sdr::NavState::p_radps)
      .def_readwrite("q_radps", &sdr::NavState::q_radps)
      .def_readwrite("r_radps", &sdr::NavState::r_radps)
      .def_readwrite("qbar_Pa", &sdr::NavState::qbar_Pa)
      .def_readwrite("vinf_mps", &sdr::NavState::vinf_mps)
      .def_property("window_open", [](const sdr::NavState& n) { return n.window.open; },
                    [](sdr::NavState& n, bool v) { n.window.open = v; })
      .def_property("time_since_open_s", [](const sdr::NavState& n) { return n.window.time_since_open_s; },
                    [](sdr::NavState& n, double v) { n.window.time_since_open_s = v; })
      .def_property("time_to_close_s", [](const sdr::NavState& n) { return n.window.time_to_close_s; },
                    [](sdr::NavState& n, double v) { n.window.time_to_close_s = v; });

  py::class_<PyStrategy>(m, "Strategy", "A release strategy of the flight software, stepped frame by frame.")
      .def(py::init<const std::string&, const py::dict&, const py::dict&>(), py::arg("name"), py::arg("vehicle"),
           py::arg("settings") = py::dict())
      .def("step", &PyStrategy::step, py::arg("nav"), "One frame: NavState in, the decision (a dict) out.")
      .def("reset", &PyStrategy::reset, "Forget everything: a new flight starts.")
      .def_property_readonly("name", &PyStrategy::name);
}
