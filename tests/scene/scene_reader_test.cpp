#include <doctest/doctest.h>

#include <algorithm>

#include "scene/scenario_reader.h"
#include "scene_test_support.h"

using namespace chutesim;
using chutesim::test::dataPath;
using chutesim::test::inputErrorOf;
using chutesim::test::ScratchDir;

namespace {

// A scene that includes the complete test base and overrides it with `body`, read as if it were a
// file beside the base (so includes and assets resolve there).
ScenarioSpec readOverride(const std::string& body) {
  return readScenarioText("<scene>\n<include file=\"base_ok.xml\"/>\n" + body + "\n</scene>\n",
                          dataPath("inline.xml"));
}

std::optional<InputError> overrideError(const std::string& body) {
  return inputErrorOf([&] { readOverride(body); });
}

}  // namespace

TEST_CASE("scene: the test base reads, with defaults from the grammar") {
  const ScenarioSpec s = readScenario(dataPath("base_ok.xml"));
  CHECK(s.title == "test base");
  CHECK(s.parachutes.size() == 3);
  CHECK(s.parachutes[0].apparent_mass_coeff == 0.5);
  CHECK(s.parachutes[0].inflated_diameter_ratio == 0.7);
  CHECK(s.parachutes[0].stages[0].fill_constant == 8.0);
  CHECK(s.parachutes[0].mortar_direction.isApprox(Vec3(0.83, 0, -0.56).normalized()));
  CHECK(s.sequence.run_after_release_s == 20.0);
  CHECK(s.release.strategy == "time");
  CHECK(s.gravity_mps2 == kStandardGravity);
  CHECK(s.initial.heading_rad == 0.0);
  CHECK(s.path == dataPath("base_ok.xml"));
}

TEST_CASE("scene: units in context (ft, lb, deg, deg/s, element-wide unit, slug*ft^2)") {
  const ScenarioSpec s = readOverride(R"(
    <vehicle>
      <mass value="20503 lb"/>
      <inertia xx="17701" yy="15489" zz="15120" unit="slug*ft^2"/>
      <cg x="43.307" y="0" z="-3.937" unit="in"/>
    </vehicle>
    <parachute name="drogue">
      <riser length="100 ft" stiffness="2741 lbf/ft"/>
      <deploy altitude="7.5 km"/>
    </parachute>
    <initial alpha="2.8798 rad" flight_path="-60">
      <rates p="1" q="-2 deg/s" r="0.01 rad/s"/>
    </initial>
    <wind shear="0.002 1/s" direction_offset="10"/>
    <integration step="1 ms" record_every="10"/>
    <sequence latency="70 ms"/>)");
  CHECK(s.vehicle.mass_kg == doctest::Approx(9300.0).epsilon(1e-4));
  CHECK(s.vehicle.inertia_kgm2(0, 0) == doctest::Approx(24000.0).epsilon(1e-4));
  CHECK(s.vehicle.cg().x() == doctest::Approx(1.10).epsilon(1e-4));
  CHECK(s.vehicle.cg().z() == doctest::Approx(-0.10).epsilon(1e-4));
  CHECK(s.parachutes[0].riser.length_m == doctest::Approx(30.48));
  CHECK(s.parachutes[0].riser.stiffness_Npm == doctest::Approx(40000.0).epsilon(1e-3));
  CHECK(s.parachutes[0].deploy_altitude_m == 7500.0);
  CHECK(s.initial.alpha_rad == doctest::Approx(2.8798));
  CHECK(s.initial.flight_path_rad == doctest::Approx(-60.0 * kDegToRad));
  CHECK(s.initial.rates_radps.x() == doctest::Approx(kDegToRad));  // no unit: deg/s
  CHECK(s.initial.rates_radps.y() == doctest::Approx(-2 * kDegToRad));
  CHECK(s.initial.rates_radps.z() == doctest::Approx(0.01));
  CHECK(s.wind.shear_per_s == 0.002);
  CHECK(s.wind.direction_offset_rad == doctest::Approx(10 * kDegToRad));
  CHECK(s.integration.step_s == doctest::Approx(0.001));
  CHECK(s.sequence.release_latency_s == doctest::Approx(0.070));
}

TEST_CASE("scene: an out-of-range value is reported in the unit it was written in") {
  const auto e = overrideError("<integration step=\"50 ms\" record_every=\"5\"/>");
  REQUIRE(e.has_value());
  CHECK(e->message() == "attribute 'step' = 50 ms is out of range (must be in [0.1, 20] ms)");
  CHECK(e->where().line == 3);
  CHECK(e->where().element == "integration");
}

TEST_CASE("scene: the run's end and the surface: defaults, units, and a surface not below the window") {
  const ScenarioSpec base = readScenario(dataPath("base_ok.xml"));
  CHECK(base.sequence.end == RunEnd::kRelease);
  CHECK(base.sequence.surface_altitude_m == 0.0);
  const ScenarioSpec s = readOverride("<sequence end=\"splashdown\" surface_altitude=\"1000 ft\"/>");
  CHECK(s.sequence.end == RunEnd::kSplashdown);
  CHECK(s.sequence.surface_altitude_m == doctest::Approx(304.8));
  CHECK(s.sequence.window.open_altitude_m == base.sequence.window.open_altitude_m);  // kept from the base
  CHECK(readOverride("<sequence surface_altitude=\"-400\"/>").sequence.surface_altitude_m == -400.0);
  // The window written after the surface, in the same element: the error is at the surface.
  const auto e = overrideError("<sequence surface_altitude=\"2500\">\n<window open_altitude=\"2400\"/>\n</sequence>");
  REQUIRE(e.has_value());
  CHECK(e->where().line == 3);
  CHECK(e->message().find("surface_altitude 2500 m must be below the window open_altitude 2400 m (") == 0);
  // A window lowered to the default surface: the error is at the window.
  const auto w = overrideError("<sequence>\n<window open_altitude=\"0\"/>\n</sequence>");
  REQUIRE(w.has_value());
  CHECK(w->where().line == 4);
  CHECK(w->message().find("surface_altitude 0 m must be below the window open_altitude 0 m") == 0);
}

TEST_CASE("scene: an override changes one attribute and keeps the rest") {
  const ScenarioSpec base = readScenario(dataPath("base_ok.xml"));
  const ScenarioSpec s = readOverride("<parachute name=\"drogue\"><riser stiffness=\"50000\"/></parachute>");
  const ParachuteSpec& d = s.parachutes[0];
  CHECK(d.riser.stiffness_Npm == 50000.0);
  CHECK(d.riser.length_m == base.parachutes[0].riser.length_m);
  CHECK(d.riser.damping_Nspm == base.parachutes[0].riser.damping_Nspm);
  CHECK(d.attach_m.size() == 2);
  CHECK(d.stages.size() == 2);
  CHECK(s.parachutes.size() == 3);
  CHECK(s.vehicle.mass_kg == base.vehicle.mass_kg);
  // The overridden attribute points at the override, the kept ones at the base.
  CHECK(d.riser.loc.file == dataPath("inline.xml"));
  CHECK(s.vehicle.loc.file == dataPath("base_ok.xml"));
}

TEST_CASE("scene: a LIST in an override replaces the base's list wholesale") {
  const ScenarioSpec s = readOverride(R"(
    <parachute name="drogue">
      <attach x="3.5" y="0" z="-1.9"/>
      <stage drag_area="10"/>
      <stage drag_area="15" delay="3"/>
      <stage drag_area="21" delay="3"/>
    </parachute>
    <wind><point altitude="100" speed="1" direction="90"/></wind>)");
  const ParachuteSpec& d = s.parachutes[0];
  REQUIRE(d.attach_m.size() == 1);
  CHECK(d.attach_m[0].isApprox(Vec3(3.5, 0, -1.9)));
  REQUIRE(d.stages.size() == 3);
  CHECK(d.stages[0].drag_area_m2 == 10.0);
  CHECK(d.stages[2].delay_s == 3.0);
  CHECK(d.riser.length_m == 30.5);  // not a list: kept
  REQUIRE(s.wind.profile.size() == 1);
  CHECK(s.wind.profile[0].altitude_m == 100.0);
}

TEST_CASE("scene: a new parachute name adds a parachute; failures are a list") {
  const ScenarioSpec s = readOverride(R"(
    <parachute name="spare" kind="drogue">
      <attach x="3" y="0" z="-1"/>
      <riser length="30" stiffness="1000" damping="0"/>
      <canopy mass="10" diameter="5"/>
      <stage drag_area="5"/>
      <deploy trigger="altitude" altitude="5000"/>
      <mortar_direction x="1" y="0" z="-1"/>
    </parachute>
    <failure parachute="spare" index="0"/>)");
  REQUIRE(s.parachutes.size() == 4);
  CHECK(s.parachutes[3].name == "spare");
  REQUIRE(s.failures.size() == 1);
  CHECK(s.failures[0].loc.line == 12);
}

TEST_CASE("scene: an element-wide unit applies only within the file that writes it") {
  // The base writes mass value="9300" (kg); an override's unit="lb" must not reinterpret it.
  const auto e = overrideError("<vehicle><mass unit=\"lb\"/></vehicle>");
  CHECK_FALSE(e.has_value());
  CHECK(readOverride("<vehicle><mass unit=\"lb\"/></vehicle>").vehicle.mass_kg == 9300.0);
  CHECK(readOverride("<vehicle><mass value=\"1000\" unit=\"lb\"/></vehicle>").vehicle.mass_kg ==
        doctest::Approx(453.59237));
}

TEST_CASE("scene: an element-wide unit must fit every unitless dimensional attribute") {
  const auto e = overrideError("<parachute name=\"drogue\"><riser length=\"100\" stiffness=\"40000\" unit=\"ft\"/></parachute>");
  REQUIRE(e.has_value());
  CHECK(e->message().find("unit 'ft' is of length but attribute 'stiffness' is a stiffness") != std::string::npos);
  // With its own unit the stiffness is fine.
  CHECK(readOverride("<parachute name=\"drogue\"><riser length=\"100\" stiffness=\"40000 N/m\" unit=\"ft\"/></parachute>")
            .parachutes[0]
            .riser.length_m == doctest::Approx(30.48));
}

TEST_CASE("scene: later includes override earlier ones; the including file overrides both") {
  ScratchDir dir("later_includes");
  dir.write("a.xml", "<scene title=\"a\"><gravity value=\"1\"/><release strategy=\"time\"/></scene>");
  dir.write("b.xml", "<scene title=\"b\"><gravity value=\"2\"/></scene>");
  const std::string top = "<scene title=\"top\">\n<include file=\"" + test::dataPath("base_ok.xml") +
                          "\"/>\n<include file=\"a.xml\"/>\n<include file=\"b.xml\"/>\n</scene>";
  const ScenarioSpec s = readScenarioText(top, dir.file("top.xml"));
  CHECK(s.gravity_mps2 == 2.0);
  CHECK(s.title == "top");
}

TEST_CASE("scene: dispersions merge by path: an override replaces one whole, the others stay in order") {
  ScratchDir dir("dispersions_by_path");
  dir.write("campaign.xml", "<scene>\n<include file=\"" + test::dataPath("base_ok.xml") +
                                "\"/>\n"
                                "<dispersion path=\"vehicle.mass\" distribution=\"normal\" sigma=\"10 kg\"/>\n"
                                "<dispersion path=\"vehicle.aero.cmq_factor\" distribution=\"uniform\" mode=\"set\" min=\"0.5\" max=\"1.5\"/>\n"
                                "<dispersion path=\"initial.alpha\" distribution=\"normal\" sigma=\"5 deg\"/>\n</scene>");
  const std::string top =
      "<scene>\n<include file=\"campaign.xml\"/>\n"
      "<dispersion path=\"vehicle.aero.cmq_factor\" distribution=\"choice\" mode=\"set\" values=\"1.5\"/>\n"
      "<dispersion path=\"initial.beta\" distribution=\"normal\" sigma=\"2 deg\"/>\n</scene>";
  const ScenarioSpec s = readScenarioText(top, dir.file("top.xml"));
  REQUIRE(s.dispersions.size() == 4);
  CHECK(s.dispersions[0].path == "vehicle.mass");
  CHECK(s.dispersions[1].path == "vehicle.aero.cmq_factor");
  CHECK(s.dispersions[1].dist == DispersionSpec::Distribution::kChoice);  // replaced whole: no min/max left over
  CHECK(s.dispersions[1].values == std::vector<double>{1.5});
  CHECK(s.dispersions[1].loc.line == 3);  // the override's line
  CHECK(s.dispersions[2].path == "initial.alpha");
  CHECK(s.dispersions[3].path == "initial.beta");
}

TEST_CASE("scene: include cycles through several files and too deep nesting are errors") {
  ScratchDir dir("cycles");
  dir.write("a.xml", "<scene>\n<include file=\"b.xml\"/>\n</scene>");
  dir.write("b.xml", "<scene>\n\n<include file=\"a.xml\"/>\n</scene>");
  auto e = inputErrorOf([&] { readScenario(dir.file("a.xml")); });
  REQUIRE(e.has_value());
  CHECK(e->where().file == dir.file("b.xml"));
  CHECK(e->where().line == 3);
  CHECK(e->message() == "include cycle: a.xml -> b.xml -> a.xml");

  for (int i = 0; i < 20; ++i) {
    const std::string name = std::string("d").append(std::to_string(i)).append(".xml");
    const std::string next = std::string("d").append(std::to_string(i + 1)).append(".xml");
    dir.write(name, std::string("<scene><include file=\"").append(next).append("\"/></scene>"));
  }
  dir.write("d20.xml", "<scene/>");
  e = inputErrorOf([&] { readScenario(dir.file("d0.xml")); });
  REQUIRE(e.has_value());
  CHECK(e->message().find("nested deeper than 16") != std::string::npos);
  CHECK(e->where().file == dir.file("d16.xml"));
}

TEST_CASE("scene: a missing top file is an error naming it") {
  const auto e = inputErrorOf([] { readScenario("no/such/scene.xml"); });
  REQUIRE(e.has_value());
  CHECK(std::string(e->what()).find("no/such/scene.xml") != std::string::npos);
}

TEST_CASE("scene: absent assets are reported at the attribute that names them") {
  const auto e = overrideError("<vehicle>\n<mesh\n file=\"missing.obj\"/></vehicle>");
  REQUIRE(e.has_value());
  CHECK(e->where().line == 5);
  CHECK(e->message().find("cannot read mesh") != std::string::npos);
  const auto bad_mesh = overrideError("<vehicle><mesh file=\"not_a_mesh.obj\"/></vehicle>");
  REQUIRE(bad_mesh.has_value());
  CHECK(bad_mesh->message().find("cannot load mesh") != std::string::npos);
}

// No silent defaults (issue 18): the scene records every grammar default it took, attribute by
// attribute and element by element, for `chutesim info` to list; what the scene writes is not there.
TEST_CASE("scene: the defaults taken are listed, what the scene writes is not") {
  const ScenarioSpec s = readScenario(dataPath("base_ok.xml"));
  const auto has = [&](const std::string& line) {
    return std::find(s.defaults_taken.begin(), s.defaults_taken.end(), line) != s.defaults_taken.end();
  };
  CHECK(has("sequence/window length = 5"));
  CHECK(has("vehicle[capsule]/mesh unit = m"));
  CHECK(has("gravity (absent: its defaults)"));
  CHECK_FALSE(has("integration (absent: its defaults)"));  // base_ok writes <integration>
  CHECK_FALSE(has("vehicle[capsule]/mesh scale = 1"));     // base_ok writes its scale
  const ScenarioSpec t = readOverride("<sequence><window open_altitude=\"2438.4\" length=\"4 s\"/></sequence>");
  CHECK(std::find(t.defaults_taken.begin(), t.defaults_taken.end(), "sequence/window length = 5") == t.defaults_taken.end());
}
