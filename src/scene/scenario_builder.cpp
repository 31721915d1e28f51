#include "scene/scenario_builder.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <cstdio>
#include <map>

#include "core/bridle.h"
#include "core/input_error.h"
#include "core/number_format.h"
#include "core/quoted_input.h"
#include "core/units.h"
#include "scene/attribute_value.h"
#include "scene/quantity.h"
#include "scene/scene_path.h"

namespace chutesim {
namespace {

// A path attribute resolved against the file it was written in.
std::string pathOf(const ElementReader& e, const std::string& name) {
  return resolveScenePath(e.where(name).file, e.text(name));
}

// Inertia tensor from its six elements; positive definite with principal moments that a rigid
// body can have (each at most the sum of the other two).
Mat3 readInertia(const ElementReader& e) {
  Mat3 j;
  const double xy = e.number("xy"), xz = e.number("xz"), yz = e.number("yz");
  j << e.number("xx"), xy, xz, xy, e.number("yy"), yz, xz, yz, e.number("zz");
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(j);
  const Vec3 p = solver.eigenvalues();  // ascending
  const std::string moments = formatNumber(p[0]) + ", " + formatNumber(p[1]) + ", " + formatNumber(p[2]) + " kg*m^2";
  if (!(p[0] > 0.0)) {
    throw InputError(e.loc(), "inertia tensor is not positive definite (principal moments " + moments + ")");
  }
  if (p[0] + p[1] < p[2] * (1.0 - 1e-12)) {
    throw InputError(e.loc(), "principal moments " + moments + " violate the triangle inequality I1 + I2 >= I3 (" +
                                  formatNumber(p[0]) + " + " + formatNumber(p[1]) + " < " + formatNumber(p[2]) + "): no rigid body has them");
  }
  return j;
}

VehicleSpec readVehicle(const ElementReader& v, ScenarioSources& sources) {
  VehicleSpec out;
  out.name = v.text("name");
  out.loc = v.loc();
  out.mass_kg = ElementReader(*v.child("mass")).number("value");
  out.inertia_kgm2 = readInertia(ElementReader(*v.child("inertia")));
  out.aero.cg_m = ElementReader(*v.child("cg")).xyz();
  out.aero.moment_reference_m = ElementReader(*v.child("moment_reference")).xyz();
  const ElementReader ref(*v.child("reference"));
  out.aero.reference_area_m2 = ref.number("area");
  out.aero.reference_length_m = ref.number("length");
  const ElementReader aero(*v.child("aero"));
  out.aero.static_alpha_table = pathOf(aero, "static_alpha");
  out.aero.static_beta_table = pathOf(aero, "static_beta");
  out.aero.damping_table = pathOf(aero, "damping");
  out.aero.cmq_factor = aero.number("cmq_factor");
  out.aero.plane_symmetric = aero.text("symmetry") == "plane";
  out.aero.loc = aero.loc();
  sources.static_alpha = aero.where("static_alpha");
  sources.static_beta = aero.where("static_beta");
  sources.damping = aero.where("damping");
  if (const XmlNode* mesh = v.child("mesh")) {
    const ElementReader m(*mesh);
    out.mesh = pathOf(m, "file");
    sources.mesh = m.where("file");
    MeshPlacement& place = out.mesh_placement;
    place.unit_m = lookupUnit(m.text("unit"))->toSi;  // one of the grammar's choices, all lengths
    place.scale = m.number("scale");
    place.axes_text = m.text("axes");
    const std::string wrong = parseMeshAxes(place.axes_text, place.axes);
    if (!wrong.empty()) throw InputError(m.where("axes"), "<mesh>: attribute 'axes': " + wrong);
    place.offset_m = place.unit_m * Vec3(m.number("x"), m.number("y"), m.number("z"));
  }
  return out;
}

ParachuteKind kindOf(const std::string& s) {
  if (s == "main_pilot") return ParachuteKind::kMainPilot;
  if (s == "main") return ParachuteKind::kMain;
  return ParachuteKind::kDrogue;
}

DeployTrigger triggerOf(const std::string& s) {
  if (s == "release") return DeployTrigger::kRelease;
  if (s == "extraction") return DeployTrigger::kExtraction;
  return DeployTrigger::kAltitude;
}

// Resource limits on list elements: far above any real system, low enough that no scene can ask
// for unbounded work or memory (a million canopies, a billion wind points).
constexpr std::size_t kMaxParachuteKinds = 16;
constexpr std::size_t kMaxCanopiesPerKind = 16;
constexpr std::size_t kMaxStages = 16;
constexpr std::size_t kMaxWindPoints = 10000;
constexpr std::size_t kMaxFailures = 64;
constexpr std::size_t kMaxDispersions = 256;
constexpr std::size_t kMaxChoiceValues = 1000;

// The children of a tag, refused at the first one past the limit.
std::vector<const XmlNode*> limitedChildren(const ElementReader& element, const std::string& tag, std::size_t limit) {
  std::vector<const XmlNode*> out = element.children(tag);
  if (out.size() > limit) {
    throw InputError(out[limit]->loc, "more than " + std::to_string(limit) + " <" + tag +
                                          "> elements here; that is the limit");
  }
  return out;
}

// The executive runs on integer ticks (DESIGN.md convention 5): the flight-software period and the
// oracle's grid must be whole numbers of physics steps.
void checkRateGroups(const ScenarioSpec& spec) {
  const double h = spec.integration.step_s;
  const auto whole = [h](double seconds) {
    const double n = seconds / h;
    return std::abs(n - std::round(n)) < 1e-6 * std::max(1.0, n) && std::round(n) >= 1;
  };
  const double period = 1.0 / spec.release.rate_hz;
  if (!whole(period)) {
    throw InputError(spec.release.loc, "rate " + formatNumber(spec.release.rate_hz) + " Hz: its period " +
                                           formatNumber(period * 1000) + " ms is not a whole number of " +
                                           formatNumber(h * 1000) + " ms steps (<integration step>)");
  }
  if (spec.release.strategy == "oracle" && !whole(spec.release.oracle_grid_s)) {
    throw InputError(spec.release.loc, "oracle_grid " + formatNumber(spec.release.oracle_grid_s * 1000) +
                                           " ms is not a whole number of " + formatNumber(h * 1000) + " ms steps");
  }
}

// A canopy's bridle legs, which must meet: some point within every leg's length of its anchor.
std::vector<BridleLegSpec> readBridle(const ElementReader& attach) {
  std::vector<BridleLegSpec> legs;
  std::vector<BridleLeg> geometry;
  for (const XmlNode* n : limitedChildren(attach, "leg", kMaxBridleLegs)) {
    const ElementReader leg(*n);
    legs.push_back(BridleLegSpec{.anchor_m = leg.xyz(), .length_m = leg.number("length"), .loc = leg.loc()});
    geometry.push_back(BridleLeg{legs.back().anchor_m, legs.back().length_m});
  }
  if (!legs.empty() && !Bridle(geometry).confluence(attach.xyz())) {
    throw InputError(legs.front().loc, "the legs of this <attach> do not meet: no point is within every <leg>'s "
                                       "length of its anchor (lengthen them or bring the anchors together)");
  }
  return legs;
}

ParachuteSpec readParachute(const ElementReader& p, ParachuteSources& sources) {
  ParachuteSpec out;
  out.name = p.text("name");
  out.kind = kindOf(p.text("kind"));
  out.loc = p.loc();
  std::vector<const XmlNode*> attach = limitedChildren(p, "attach", kMaxCanopiesPerKind);
  bool any_altitude = false;
  const XmlNode* first_altitude = nullptr;
  bool any_legs = false;
  for (const XmlNode* a : attach) {
    const ElementReader at(*a);
    out.attach_m.push_back(at.xyz());
    any_altitude = any_altitude || at.has("deploy_altitude");
    if (at.has("deploy_altitude") && first_altitude == nullptr) first_altitude = a;
    any_legs = any_legs || !at.children("leg").empty();
  }
  if (any_legs) {
    for (const XmlNode* a : attach) out.canopy_legs.push_back(readBridle(ElementReader(*a)));
  }

  const ElementReader riser(*p.child("riser"));
  out.riser = RiserSpec{.length_m = riser.number("length"),
                        .stiffness_Npm = riser.number("stiffness"),
                        .damping_Nspm = riser.number("damping"),
                        .twist_arm_m = riser.number("twist_arm"),
                        .loc = riser.loc(),
                        .line = std::nullopt};
  if (const XmlNode* line = riser.child("line")) {
    const ElementReader l(*line);
    out.riser.line = RiserSpec::Line{.segments = static_cast<int>(l.integer("segments")),
                                     .mass_per_length_kgpm = l.number("mass_per_length"),
                                     .thickness_m = l.number("thickness"),
                                     .friction = l.number("friction"),
                                     .drag_width_m = l.number("drag_width"),
                                     .drag_coefficient = l.number("drag_coefficient"),
                                     .contact_threshold_N = l.number("contact_threshold"),
                                     .loc = l.loc()};
  }

  const ElementReader canopy(*p.child("canopy"));
  out.canopy_mass_kg = canopy.number("mass");
  out.apparent_mass_coeff = canopy.number("apparent_mass_coeff");
  out.nominal_diameter_m = canopy.number("diameter");
  out.inflated_diameter_ratio = canopy.number("inflated_ratio");
  out.packed_drag_area_m2 = canopy.number("packed_drag_area");
  out.spin_damping = canopy.number("spin_damping");

  for (const XmlNode* s : limitedChildren(p, "stage", kMaxStages)) {
    const ElementReader st(*s);
    out.stages.push_back(StageSpec{.drag_area_m2 = st.number("drag_area"),
                                   .fill_time_s = st.number("fill_time"),
                                   .fill_constant = st.number("fill_constant"),
                                   .fill_exponent = st.number("fill_exponent"),
                                   .delay_s = st.number("delay"),
                                   .opening_load_factor = st.number("opening_load_factor"),
                                   .overinflation_decay = st.number("overinflation_decay"),
                                   .loc = st.loc()});
  }

  const ElementReader deploy(*p.child("deploy"));
  const std::string trigger = deploy.text("trigger");
  out.trigger = triggerOf(trigger);
  sources = ParachuteSources{deploy.loc(), deploy.where("altitude"), deploy.where("extracted_by"), {}};
  if (any_altitude && out.trigger != DeployTrigger::kAltitude) {
    throw InputError(ElementReader(*first_altitude).where("deploy_altitude"),
                     "attribute 'deploy_altitude' applies only to a parachute with trigger=\"altitude\"");
  }
  if (out.trigger == DeployTrigger::kAltitude) {
    // Every canopy needs an altitude: its own, or the parachute's.
    bool all_own = any_altitude;
    for (const XmlNode* a : attach) all_own = all_own && ElementReader(*a).has("deploy_altitude");
    if (!deploy.has("altitude") && !all_own) {
      throw InputError(deploy.loc(), "missing attribute 'altitude' (required with trigger=\"altitude\" unless every "
                                     "<attach> gives its deploy_altitude)");
    }
    if (deploy.has("altitude")) out.deploy_altitude_m = deploy.number("altitude");
    for (const XmlNode* a : attach) {
      const ElementReader at(*a);
      if (any_altitude) {
        out.canopy_deploy_altitudes_m.push_back(at.has("deploy_altitude") ? at.number("deploy_altitude")
                                                                          : std::numeric_limits<double>::quiet_NaN());
      }
      sources.canopy_altitudes.push_back(at.has("deploy_altitude") ? at.where("deploy_altitude") : sources.altitude);
    }
    if (!deploy.has("altitude")) out.deploy_altitude_m = out.canopy_deploy_altitudes_m.front();
  }
  // An altitude or extracted_by with another trigger is ignored rather than an error: an override may
  // change the trigger of a base parachute (a main from its pilot to its own mortar) but cannot delete
  // the base's attribute.
  out.mortar_speed_mps = deploy.number("mortar_speed");
  if (out.trigger == DeployTrigger::kExtraction) out.extracted_by = deploy.text("extracted_by");
  if (out.trigger == DeployTrigger::kExtraction && out.extracted_by.empty()) {
    throw InputError(deploy.loc(), "missing attribute 'extracted_by' (required with trigger=\"extraction\": the name "
                                   "of the main_pilot or drogue parachute that extracts it)");
  }

  const std::vector<const XmlNode*> dirs = limitedChildren(p, "mortar_direction", kMaxCanopiesPerKind);
  if (dirs.size() != 1 && dirs.size() != attach.size()) {
    throw InputError(ElementReader(*dirs[1]).loc(), "parachute '" + out.name + "' has " + std::to_string(attach.size()) +
                                                        " canopies and " + std::to_string(dirs.size()) +
                                                        " <mortar_direction>: give one for every canopy, or one per canopy");
  }
  for (const XmlNode* n : dirs) {
    const ElementReader dir(*n);
    const Vec3 d = dir.xyz();
    if (!(d.norm() > 1e-9)) throw InputError(dir.loc(), "mortar_direction must be a nonzero vector");
    if (dirs.size() > 1) out.canopy_mortar_directions.push_back(d.normalized());
  }
  out.mortar_direction = ElementReader(*dirs.front()).xyz().normalized();
  return out;
}

SequenceSpec readSequence(const ElementReader& s, ScenarioSources& sources) {
  SequenceSpec out;
  out.release_latency_s = s.number("latency");
  out.run_after_release_s = s.number("run_after_release");
  out.max_time_s = s.number("max_time");
  out.end = s.text("end") == "splashdown" ? RunEnd::kSplashdown : RunEnd::kRelease;
  out.surface_altitude_m = s.number("surface_altitude");
  out.loc = s.loc();
  out.window.loc = s.loc();
  if (const XmlNode* w = s.child("window")) {
    const ElementReader win(*w);
    out.window = WindowSpec{.open_altitude_m = win.number("open_altitude"),
                            .open_min_time_s = win.number("open_min_time"),
                            .length_s = win.number("length"),
                            .loc = win.loc()};
    sources.window_open_altitude = win.where("open_altitude");
  }
  // A surface left at its default is checked against the window where the window was written.
  sources.surface_altitude = s.has("surface_altitude") ? s.where("surface_altitude") : sources.window_open_altitude;
  return out;
}

WindSpec readWind(const ElementReader& w) {
  WindSpec out;
  out.speed_scale = w.number("speed_scale");
  out.direction_offset_rad = w.number("direction_offset");
  out.shear_per_s = w.number("shear");
  out.loc = w.loc();
  const XmlNode* previous = nullptr;
  for (const XmlNode* p : limitedChildren(w, "point", kMaxWindPoints)) {
    const ElementReader pt(*p);
    const WindPoint point{pt.number("altitude"), pt.number("speed"), pt.number("direction")};
    if (!out.profile.empty() && !(point.altitude_m > out.profile.back().altitude_m)) {
      throw InputError(pt.where("altitude"), "wind point altitudes must be strictly increasing: " +
                                                 formatNumber(point.altitude_m) + " m follows " +
                                                 formatNumber(out.profile.back().altitude_m) + " m (line " +
                                                 std::to_string(previous->loc.line) + ")");
    }
    out.profile.push_back(point);
    previous = p;
  }
  return out;
}

TurbulenceSpec readTurbulence(const ElementReader& t) {
  TurbulenceSpec out;
  const std::string intensity = t.text("intensity");
  out.intensity = intensity == "light"      ? TurbulenceIntensity::kLight
                  : intensity == "moderate" ? TurbulenceIntensity::kModerate
                  : intensity == "severe"   ? TurbulenceIntensity::kSevere
                                            : TurbulenceIntensity::kNone;
  out.sigma_mps = t.number("sigma");
  if (out.sigma_mps != -1.0 && !(out.sigma_mps > 0.0)) {
    throw InputError(t.where("sigma"), "attribute 'sigma' must be -1 (use the intensity's sigma) or > 0 m/s");
  }
  out.length_scale_m = t.number("length_scale");
  out.loc = t.loc();
  return out;
}

InitialStateSpec readInitial(const ElementReader& i) {
  InitialStateSpec out;
  out.altitude_m = i.number("altitude");
  out.speed_mps = i.number("speed");
  out.flight_path_rad = i.number("flight_path");
  out.heading_rad = i.number("heading");
  out.alpha_rad = i.number("alpha");
  out.beta_rad = i.number("beta");
  out.bank_rad = i.number("bank");
  out.loc = i.loc();
  if (const XmlNode* r = i.child("rates")) {
    const ElementReader rates(*r);
    out.rates_radps = Vec3(rates.number("p"), rates.number("q"), rates.number("r"));
  }
  return out;
}

// The run length must not record more than kMaxRecordedRows rows.
void checkRecordCount(const IntegrationSpec& integration, double max_time_s) {
  const double rows = max_time_s / (integration.step_s * integration.record_every);
  if (rows > kMaxRecordedRows) {
    throw InputError(integration.loc, "max_time " + formatNumber(max_time_s) + " s / (step " + formatNumber(integration.step_s) +
                                          " s * record_every " + std::to_string(integration.record_every) +
                                          ") would record " + formatNumber(rows) + " rows, more than the limit of " +
                                          formatNumber(kMaxRecordedRows) + "; raise record_every or step");
  }
}

// The dispersion's path, checked against the path grammar and against this scenario's parachutes
// and stages (which are read before the dispersions).
const DispersionPathRule& checkDispersionPath(const ElementReader& d, const ScenarioSpec& spec) {
  const std::string path = d.text("path");
  const auto match = matchDispersionPath(path);
  if (!match) {
    throw InputError(d.where("path"), "unknown dispersion path " + quotedInput(path) +
                                          " (valid paths include vehicle.mass, vehicle.inertia.yy, initial.rates.q, "
                                          "parachute.<name>.stage.<k>.drag_area, wind.speed_scale; scenes/README.md "
                                          "lists them all)");
  }
  if (!match->parachute.empty()) {
    const ParachuteSpec* chute = nullptr;
    std::string names;
    for (const auto& p : spec.parachutes) {
      if (p.name == match->parachute) chute = &p;
      names += (names.empty() ? "" : ", ") + p.name;
    }
    if (chute == nullptr) {
      throw InputError(d.where("path"), "dispersion path " + quotedInput(path) + ": no parachute named '" + match->parachute +
                                            "' (parachutes: " + names + ")");
    }
    const bool attach = match->attachIndexed();
    const std::size_t count = attach ? chute->attach_m.size() : chute->stages.size();
    if (match->stage > count) {
      throw InputError(d.where("path"), "dispersion path " + quotedInput(path) + ": parachute '" + chute->name + "' has " +
                                            std::to_string(count) + (attach ? " canopy(ies)" : " stage(s)") +
                                            "; k is 1-based");
    }
  }
  return *match->rule;
}

// <failure>: each mode's own attributes are required with it and refused with any other (an
// attribute that would be silently ignored is a mistake in a failure study).
FailureSpec readFailure(const ElementReader& f) {
  FailureSpec out{.parachute = f.text("parachute"), .index = static_cast<int>(f.integer("index")), .mode = f.text("mode"),
                  .loc = f.loc()};
  const struct {
    const char* attribute;
    const char* modes;  // the modes it belongs to, as written in the message
    bool wanted;
  } own[] = {{"load", "mode=\"riser_break\"", out.mode == "riser_break"},
             {"stage", "mode=\"reefing_cut_fails\" or \"late_disreef\"", out.mode == "reefing_cut_fails" || out.mode == "late_disreef"},
             {"delay", "mode=\"late_disreef\"", out.mode == "late_disreef"}};
  for (const auto& a : own) {
    if (a.wanted && !f.has(a.attribute)) {
      throw InputError(f.loc(), std::string("missing attribute '") + a.attribute + "' (required with " + a.modes + ")");
    }
    if (!a.wanted && f.has(a.attribute)) {
      throw InputError(f.where(a.attribute), std::string("attribute '") + a.attribute + "' applies only to " + a.modes);
    }
  }
  if (f.has("load")) out.load_N = f.number("load");
  if (f.has("stage")) out.stage = static_cast<int>(f.integer("stage"));
  if (f.has("delay")) out.delay_s = f.number("delay");
  return out;
}

// P(lo <= X <= hi) for X ~ N(mean, sigma^2).
double normalMass(double mean, double sigma, double lo, double hi) {
  const double k = 1.0 / (sigma * std::sqrt(2.0));
  return 0.5 * (std::erfc((lo - mean) * k) - std::erfc((hi - mean) * k));
}

DispersionSpec readDispersion(const ElementReader& d, const ScenarioSpec& spec) {
  using Dist = DispersionSpec::Distribution;
  using Mode = DispersionSpec::Mode;
  DispersionSpec out;
  out.path = d.text("path");
  out.loc = d.loc();
  const DispersionPathRule& rule = checkDispersionPath(d, spec);
  const std::string mode = d.text("mode");
  out.mode = mode == "scale" ? Mode::kScale : mode == "set" ? Mode::kSet : Mode::kAdd;
  const std::string dist = d.text("distribution");
  out.dist = dist == "truncated_normal" ? Dist::kTruncatedNormal
             : dist == "uniform"        ? Dist::kUniform
             : dist == "choice"         ? Dist::kChoice
                                        : Dist::kNormal;

  // The draw's dimension: the path's, except in scale mode (a factor). Its unit: unit="...", else
  // the dimension's default (deg for angles, as everywhere in a scene).
  const Dimension dim = out.mode == Mode::kScale ? Dimension::kNone : rule.dimension();
  const std::string dim_text = std::string(dimensionName(dim)) + " (units: " + unitsOf(dim) + ")";
  std::string unit(defaultUnitFor(dim));
  if (d.has("unit")) {
    unit = d.text("unit");
    const auto info = lookupUnit(unit);
    const std::string takes = "path '" + out.path + "' in " + mode + " mode takes a " + dim_text;
    if (!info) throw InputError(d.where("unit"), "unknown unit " + quotedInput(unit) + "; " + takes);
    if (info->dimension != dim) {
      throw InputError(d.where("unit"), "unit " + quotedInput(unit) + " is of " + std::string(dimensionName(info->dimension)) +
                                            ", but " + takes);
    }
  }
  const auto quantity = [&](const std::string& name, const std::string& text) {
    return parseQuantity(text, dim, unit, name, d.where(name)).si;
  };
  const auto number = [&](const std::string& name) { return quantity(name, d.text(name)); };

  // Exactly the attributes the distribution uses, so that a misplaced one is not silently ignored.
  const bool normal_like = out.dist == Dist::kNormal || out.dist == Dist::kTruncatedNormal;
  const bool bounded = out.dist == Dist::kTruncatedNormal || out.dist == Dist::kUniform;
  const auto uses = [&](const std::string& name) {
    if (name == "mean" || name == "sigma") return normal_like;
    if (name == "min" || name == "max") return bounded;
    return out.dist == Dist::kChoice;  // values
  };
  for (const std::string name : {"mean", "sigma", "min", "max", "values"}) {
    if (d.has(name) && !uses(name)) {
      throw InputError(d.where(name), "attribute '" + name + "' does not apply to distribution=\"" + dist + "\"");
    }
    const bool needed = uses(name) && (name != "mean" || out.mode == Mode::kSet);
    if (needed && !d.has(name)) {
      throw InputError(d.loc(), "missing attribute '" + name + "' (required with distribution=\"" + dist + "\"" +
                                    (name == "mean" ? " and mode=\"set\")" : ")"));
    }
  }

  if (normal_like) {
    out.mean = d.has("mean") ? number("mean") : out.mode == Mode::kScale ? 1.0 : 0.0;
    out.sigma = number("sigma");
    const bool ok = out.dist == Dist::kNormal ? out.sigma >= 0.0 : out.sigma > 0.0;
    if (!ok) {
      throw InputError(d.where("sigma"), std::string("attribute 'sigma' must be ") +
                                             (out.dist == Dist::kNormal ? ">= 0" : "> 0") + " (" + dim_text + ")");
    }
  }
  if (bounded) {
    out.min = number("min");
    out.max = number("max");
    if (!(out.max > out.min)) {
      throw InputError(d.where("max"), "attribute 'max' must be greater than 'min' (" + formatNumber(out.max) +
                                           " vs " + formatNumber(out.min) + " in SI)");
    }
  }
  // Truncated normal draws are resampled (mc/dispersion.cpp); bounds holding at least 2% of the
  // normal's probability make running out of the 1000 resamples a (0.98)^1000 < 2e-9 event.
  if (out.dist == Dist::kTruncatedNormal && !(normalMass(out.mean, out.sigma, out.min, out.max) >= 0.02)) {
    throw InputError(d.loc(), "truncated_normal: [min, max] holds " +
                                  formatNumber(normalMass(out.mean, out.sigma, out.min, out.max)) +
                                  " of the normal's probability; at least 0.02 is needed (widen the bounds or move the mean)");
  }
  if (out.dist == Dist::kChoice) {
    const std::string text = d.text("values");
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      if (out.values.size() == kMaxChoiceValues) {
        throw InputError(d.where("values"), "more than " + std::to_string(kMaxChoiceValues) + " values; that is the limit");
      }
      out.values.push_back(quantity("values", text.substr(start, comma - start)));
      start = comma + 1;
    }
  }
  return out;
}

// Every <dispersion>, in order. A path is dispersed at most once (each path keys its own random
// stream): the merge keys dispersions by path and rejects a repeat within a file (include_merge.cpp).
std::vector<DispersionSpec> readDispersions(const ElementReader& root, const ScenarioSpec& spec) {
  std::vector<DispersionSpec> out;
  for (const XmlNode* n : limitedChildren(root, "dispersion", kMaxDispersions)) out.push_back(readDispersion(ElementReader(*n), spec));
  return out;
}

}  // namespace

BuiltScenario buildScenario(const XmlNode& scene, const std::string& path) {
  BuiltScenario built;
  ScenarioSpec& spec = built.spec;
  ScenarioSources& sources = built.sources;
  const ElementReader root(scene);
  spec.path = path;
  spec.title = root.text("title");
  sources.scene = root.loc();
  sources.window_open_altitude = sources.surface_altitude = root.loc();
  // Blocks the scene does not write keep their defaults and point at the scene element.
  spec.sequence.loc = spec.sequence.window.loc = spec.release.loc = spec.atmosphere.loc = root.loc();
  spec.navigation.loc = root.loc();
  spec.wind.loc = spec.turbulence.loc = spec.integration.loc = root.loc();

  spec.vehicle = readVehicle(ElementReader(*root.child("vehicle")), sources);
  for (const XmlNode* p : limitedChildren(root, "parachute", kMaxParachuteKinds)) {
    sources.parachutes.emplace_back();
    spec.parachutes.push_back(readParachute(ElementReader(*p), sources.parachutes.back()));
  }
  if (const XmlNode* s = root.child("sequence")) spec.sequence = readSequence(ElementReader(*s), sources);
  if (const XmlNode* r = root.child("release")) {
    const ElementReader release(*r);
    ReleaseSpec& rs = spec.release;
    rs.strategy = release.text("strategy");
    rs.rate_hz = release.number("rate");
    rs.trigger_pct = release.number("trigger_pct");
    rs.pitch_band_pct = release.number("pitch_band_pct");
    rs.pitch_direction = release.text("pitch_direction");
    rs.fallback_after_s = release.number("fallback_after");
    rs.predictor_step_s = release.number("predictor_step");
    rs.predictor_max_steps = static_cast<int>(release.integer("predictor_max_steps"));
    rs.predictor_march_step_s = release.number("predictor_march_step");
    rs.latency_estimate_s = release.number("latency_estimate");
    rs.oracle_grid_s = release.number("oracle_grid");
    rs.loc = release.loc();
  }
  if (const XmlNode* n = root.child("navigation")) {
    const ElementReader nav(*n);
    spec.navigation.mode = nav.text("mode") == "perfect" ? NavMode::kPerfect : NavMode::kWindUnaware;
    spec.navigation.position_error_m =
        Vec3(nav.number("position_error_x"), nav.number("position_error_y"), nav.number("position_error_z"));
    spec.navigation.velocity_error_mps =
        Vec3(nav.number("velocity_error_x"), nav.number("velocity_error_y"), nav.number("velocity_error_z"));
    spec.navigation.loc = nav.loc();
  }
  if (const XmlNode* a = root.child("atmosphere")) {
    const ElementReader atm(*a);
    spec.atmosphere = AtmosphereSpec{.model = atm.text("model"),
                                     .temperature_offset_K = atm.number("temperature_offset"),
                                     .density_scale = atm.number("density_scale"),
                                     .loc = atm.loc()};
  }
  if (const XmlNode* w = root.child("wind")) spec.wind = readWind(ElementReader(*w));
  if (const XmlNode* t = root.child("turbulence")) spec.turbulence = readTurbulence(ElementReader(*t));
  const ElementReader initial(*root.child("initial"));
  spec.initial = readInitial(initial);
  sources.initial_altitude = initial.where("altitude");
  for (const XmlNode* f : limitedChildren(root, "failure", kMaxFailures)) {
    const ElementReader failure(*f);
    spec.failures.push_back(readFailure(failure));
    sources.failures.push_back(FailureSources{failure.where("parachute"), failure.where("index"), failure.where("stage")});
  }
  if (const XmlNode* imp = root.child("impose")) {
    const ElementReader e(*imp);
    ImposeSpec is;
    is.event = e.text("event");
    if (e.has("alpha")) is.alpha_rad = e.number("alpha");
    if (e.has("beta")) is.beta_rad = e.number("beta");
    if (e.has("p")) is.rates_radps.x() = e.number("p");
    if (e.has("q")) is.rates_radps.y() = e.number("q");
    if (e.has("r")) is.rates_radps.z() = e.number("r");
    is.loc = e.loc();
    spec.impose = is;
  }
  if (const XmlNode* i = root.child("integration")) {
    const ElementReader integration(*i);
    spec.integration = IntegrationSpec{.step_s = integration.number("step"),
                                       .record_every = static_cast<int>(integration.integer("record_every")),
                                       .loc = integration.loc()};
  }
  checkRecordCount(spec.integration, spec.sequence.max_time_s);
  checkRateGroups(spec);
  if (const XmlNode* g = root.child("gravity")) spec.gravity_mps2 = ElementReader(*g).number("value");
  spec.dispersions = readDispersions(root, spec);
  return built;
}

}  // namespace chutesim
