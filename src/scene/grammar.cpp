#include "scene/grammar.h"

#include <cmath>
#include <sstream>

namespace chutesim {
namespace {

AttributeRule quantity(std::string_view name, Dimension d, std::string_view doc) {
  AttributeRule r;
  r.name = name;
  r.kind = ValueKind::kQuantity;
  r.dimension = d;
  r.default_unit = defaultUnitFor(d);
  r.doc = doc;
  return r;
}

AttributeRule integer(std::string_view name, std::string_view doc) {
  AttributeRule r;
  r.name = name;
  r.kind = ValueKind::kInteger;
  r.doc = doc;
  return r;
}

AttributeRule text(std::string_view name, std::string_view doc) {
  AttributeRule r;
  r.name = name;
  r.kind = ValueKind::kText;
  r.doc = doc;
  return r;
}

AttributeRule path(std::string_view name, std::string_view doc) {
  AttributeRule r;
  r.name = name;
  r.kind = ValueKind::kPath;
  r.doc = doc;
  return r;
}

AttributeRule choice(std::string_view name, std::vector<std::string_view> choices, std::string_view doc) {
  AttributeRule r;
  r.name = name;
  r.kind = ValueKind::kChoice;
  r.choices = std::move(choices);
  r.doc = doc;
  return r;
}

// x, y, z of a point or vector in the structural frame.
std::vector<AttributeRule> xyz(Dimension d, std::string_view what) {
  return {quantity("x", d, what).req(), quantity("y", d, what).req(), quantity("z", d, what).req()};
}

// A range's bound for the grammar's text (help and scenes/README.md): 6 significant digits, which
// reads better there than core's round-trip formatNumber.
std::string formatBound(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

using D = Dimension;
using C = ChildCount;

std::vector<ElementRule> buildRules() {
  std::vector<ElementRule> rules;
  rules.push_back({"scene", "Root element: one simulation scenario.",
                   {text("title", "Free text shown in reports.").def("")},
                   {{"include", C::kList},
                    {"vehicle", C::kRequired},
                    {"parachute", C::kNamedRequired},
                    {"sequence", C::kRequired},
                    {"release", C::kOptional},
                    {"navigation", C::kOptional},
                    {"atmosphere", C::kOptional},
                    {"wind", C::kOptional},
                    {"turbulence", C::kOptional},
                    {"initial", C::kRequired},
                    {"failure", C::kList},
                    {"impose", C::kOptional},
                    {"integration", C::kOptional},
                    {"gravity", C::kOptional},
                    {"dispersion", C::kByPath}}});
  rules.push_back({"include",
                   "Reads another scene file as the BASE of this one; this file OVERRIDES it (see the merge "
                   "rule). Must come before every other element. Later includes override earlier ones.",
                   {path("file", "Scene file, relative to the including file.").req()},
                   {}});
  rules.push_back({"vehicle", "The capsule: mass properties, aerodynamics, geometry.",
                   {text("name", "Name used in reports.").def("capsule")},
                   {{"mass", C::kRequired},
                    {"inertia", C::kRequired},
                    {"cg", C::kRequired},
                    {"moment_reference", C::kRequired},
                    {"reference", C::kRequired},
                    {"aero", C::kRequired},
                    {"mesh", C::kOptional}}});
  rules.push_back({"mass", "Capsule mass.", {quantity("value", D::kMass, "Mass.").req().gt(0)}, {}});
  rules.push_back({"inertia",
                   "Inertia tensor about the CG in body axes. xy, xz, yz are the off-diagonal tensor elements "
                   "(J_xy = -integral of x y dm). Must be positive definite and its principal moments must "
                   "satisfy the triangle inequalities (I1 + I2 >= I3).",
                   {quantity("xx", D::kInertia, "Roll moment (symmetry axis).").req().gt(0),
                    quantity("yy", D::kInertia, "Pitch moment.").req().gt(0),
                    quantity("zz", D::kInertia, "Yaw moment.").req().gt(0),
                    quantity("xy", D::kInertia, "Tensor element J_xy.").def("0"),
                    quantity("xz", D::kInertia, "Tensor element J_xz.").def("0"),
                    quantity("yz", D::kInertia, "Tensor element J_yz.").def("0")},
                   {}});
  rules.push_back({"cg", "Centre of gravity, structural frame.", xyz(D::kLength, "Coordinate."), {}});
  rules.push_back({"moment_reference", "Moment reference point of the aero tables, structural frame.",
                   xyz(D::kLength, "Coordinate."), {}});
  rules.push_back({"reference", "Aerodynamic reference quantities.",
                   {quantity("area", D::kArea, "Reference area S.").req().gt(0),
                    quantity("length", D::kLength, "Reference length c.").req().gt(0)},
                   {}});
  rules.push_back({"aero",
                   "Aerodynamic tables (CSV, read by the aero module), relative to the file they are written in.",
                   {path("static_alpha", "CSV: alpha_deg, mach, CA, CN, Cm.").req(),
                    path("static_beta", "CSV: beta_deg, mach, CY, Cn.").req(),
                    path("damping", "CSV: alpha_total_deg, Cmq.").req(),
                    quantity("cmq_factor", D::kNone, "Scales the Cmq table.").def("1").ge(0),
                    choice("symmetry", {"axisymmetric", "plane"},
                           "axisymmetric: the alpha table symmetric (CA) and antisymmetric (CN, Cm) about 180 deg, "
                           "the beta table odd; plane: symmetric about the pitch plane only, the alpha table's two "
                           "halves (phi = 0 and 180 deg) free, CN and Cm zero at alpha 0 and 180 deg "
                           "(assets/aero/README.md).")
                        .def("axisymmetric")},
                   {}});
  rules.push_back({"mesh",
                   "Capsule surface for contact and rendering (OBJ, STL, ... via assimp); its groups become the "
                   "zones, named as the file names them. Placed in the structural frame by p = A (scale unit p_file) "
                   "+ unit (x, y, z); its largest diameter about +x must be within 5 % of the reference length.",
                   {path("file", "Mesh file, relative to the file it is written in.").req(),
                    choice("unit", {"m", "cm", "mm", "in", "ft"}, "Length unit of the file's coordinates and of x, y, z.")
                        .def("m"),
                    quantity("scale", D::kNone, "Scales the file's coordinates.").def("1").gt(0),
                    text("axes", "The structural axes the file's x, y and z become, e.g. \"-z x -y\" for a file "
                                 "with its y up (a right-handed signed permutation).").def("x y z"),
                    quantity("x", D::kNone, "The file's origin in the structural frame, in unit.").def("0"),
                    quantity("y", D::kNone, "The file's origin in the structural frame, in unit.").def("0"),
                    quantity("z", D::kNone, "The file's origin in the structural frame, in unit.").def("0")},
                   {}});
  rules.push_back({"parachute", "One parachute type; the number of canopies is the number of <attach> elements.",
                   {text("name", "Unique name, referred to by extracted_by and <failure>.").req(),
                    choice("kind", {"drogue", "main_pilot", "main"}, "Role in the sequence.").req()},
                   {{"attach", C::kListRequired},
                    {"riser", C::kRequired},
                    {"canopy", C::kRequired},
                    {"stage", C::kListRequired},
                    {"deploy", C::kRequired},
                    {"mortar_direction", C::kListRequired}}});
  std::vector<AttributeRule> attach = xyz(D::kLength, "Coordinate.");
  attach.push_back(quantity("deploy_altitude", D::kLength,
                            "This canopy's mortar fire altitude in place of <deploy altitude> (trigger altitude only): "
                            "canopies of one parachute fired apart.")
                       .ge(0));
  rules.push_back({"attach",
                   "Riser attach point of one canopy, structural frame. LIST: one per canopy. With <leg>s, the "
                   "pack's place (mortar or bag), and the riser runs from the legs' confluence.",
                   attach,
                   {{"leg", C::kList}}});
  std::vector<AttributeRule> leg = xyz(D::kLength, "Anchor coordinate.");
  leg.push_back(quantity("length", D::kLength, "Taut length, anchor to confluence.").req().gt(0));
  rules.push_back({"leg",
                   "One leg of the canopy's bridle: a multi-leg riser to a confluence (LIST, up to 6). The riser "
                   "runs from the confluence, which it pulls as far toward the canopy as the legs let it; the "
                   "legs are straight, inextensible and massless (give the riser the stiffness of the whole "
                   "path), and do not touch the capsule. The summary gives each leg's peak tension.",
                   leg, {}});
  rules.push_back({"riser", "Riser from the attach point to the canopy confluence.",
                   {quantity("length", D::kLength, "Unstretched length.").req().gt(0),
                    quantity("stiffness", D::kStiffness, "Stiffness of the whole riser (EA/L).").req().gt(0),
                    quantity("damping", D::kDamping, "Damping of the whole riser.").req().ge(0),
                    quantity("twist_arm", D::kLength,
                             "Effective r^2/L of the legs or lines: twist stiffness k_t = T * twist_arm; 0 = swivel.")
                        .def("0").ge(0)},
                   {{"line", C::kOptional}}});
  rules.push_back({"line",
                   "Model this riser as a line of segments that touches the capsule (riser contact), in place of "
                   "the two-point riser: the same length, stiffness and damping per unit length, its mass at the "
                   "inner nodes, cross-flow drag, Coulomb friction on the vehicle's <mesh>. It pays out of the "
                   "bag from the attach point as the canopy leaves.",
                   {integer("segments", "Number of equal segments.").def("60").ge(2).le(1000),
                    quantity("mass_per_length", D::kLinearDensity, "Riser mass per unit length.").def("0.1").gt(0),
                    quantity("thickness", D::kLength, "Riser thickness: contact is made at half of it.").def("0.04").gt(0).le(0.5),
                    quantity("friction", D::kNone, "Coulomb friction coefficient against the capsule.").def("0.3").ge(0).le(2),
                    quantity("drag_width", D::kLength, "Width for cross-flow drag (0: none).").def("0.05").ge(0),
                    quantity("drag_coefficient", D::kNone, "Cross-flow drag coefficient on that width.").def("1.2").ge(0),
                    quantity("contact_threshold", D::kForce,
                             "A touch counts as riser contact (summary riser_contact, contact_zones) when the riser presses "
                             "on a zone this hard; lighter touches (a slack riser lying on the bay) are still recorded.")
                        .def("1000").ge(0)},
                   {}});
  rules.push_back({"canopy", "Canopy properties.",
                   {quantity("mass", D::kMass, "Canopy mass.").req().gt(0),
                    quantity("apparent_mass_coeff", D::kNone, "k_a of m_a = k_a rho (pi/6) D_p^3.").def("0.5").ge(0),
                    quantity("diameter", D::kLength, "Nominal diameter D0.").req().gt(0),
                    quantity("inflated_ratio", D::kNone, "D_p / D0 when fully open.").def("0.7").gt(0).le(1),
                    quantity("packed_drag_area", D::kArea, "CdS before line stretch.").def("0.1").ge(0),
                    quantity("spin_damping", D::kNone,
                             "C_spin of the canopy's spin damping torque 1/4 rho V CdS D_p^2 C_spin omega_axis.")
                        .def("0").ge(0)},
                   {}});
  rules.push_back({"stage",
                   "One inflation or reefing stage. LIST, in order; the last is full open. Fill time is "
                   "fill_time if > 0, else fill_constant * D0 / V.",
                   {quantity("drag_area", D::kArea, "CdS at the end of this stage's fill.").req().gt(0),
                    quantity("fill_time", D::kTime, "Fixed fill time; 0 = use fill_constant.").def("0").ge(0),
                    quantity("fill_constant", D::kNone, "Knacke's fill constant k.").def("8").gt(0),
                    quantity("fill_exponent", D::kNone, "n of (t / t_fill)^n.").def("1").gt(0),
                    quantity("delay", D::kTime, "Start after the previous stage began (disreef timer).").def("0").ge(0),
                    quantity("opening_load_factor", D::kNone,
                             "Cx: the drag area overshoots to Cx * drag_area at the end of the fill (overinflation), "
                             "so the opening load at infinite mass is Cx q drag_area; 1 = no overshoot.")
                        .def("1").ge(1).le(3),
                    quantity("overinflation_decay", D::kNone,
                             "Time constant of the overshoot's decay back to drag_area, in fill times.")
                        .def("0.5").gt(0).le(10)},
                   {}});
  rules.push_back({"deploy", "What starts the deployment.",
                   {choice("trigger", {"altitude", "release", "extraction"},
                           "altitude: mortar below `altitude` (a main's once the drogues are released); release: "
                           "mortar at drogue release; extraction (mains only): pulled out by the pilot or the drogue named "
                           "in extracted_by. A main deploys by any of the three, with or without pilots.")
                        .req(),
                    quantity("altitude", D::kLength, "Mortar fire altitude; required for trigger altitude, ignored otherwise.").ge(0),
                    quantity("mortar_speed", D::kVelocity, "Ejection speed relative to the capsule.").def("30").gt(0),
                    text("extracted_by",
                         "Name of the main_pilot or drogue parachute that pulls it out (same canopy count): a pilot "
                         "when its bridle goes taut, a drogue at the release, its riser handed to the bag; required "
                         "for trigger extraction, ignored otherwise.")
                        .def("")},
                   {}});
  rules.push_back({"mortar_direction",
                   "Mortar ejection direction, structural frame; nonzero, normalised by the reader. LIST: one for "
                   "every canopy, or one per canopy in the order of <attach>.",
                   xyz(D::kNone, "Component."), {}});
  rules.push_back({"sequence", "Deployment sequence timing.",
                   {quantity("latency", D::kTime, "Release command to cutters.").def("0.07").ge(0).le(1),
                    quantity("run_after_release", D::kTime, "The run continues this long after release (at least 20 s).")
                        .def("20")
                        .ge(20),
                    quantity("max_time", D::kTime, "A run still going then is stopped as failed.").def("400").gt(0).le(3600),
                    choice("end", {"release", "splashdown"},
                           "release: the run ends run_after_release after the drogue release; splashdown: it flies "
                           "on under the mains until the capsule's CG reaches surface_altitude (landing time, "
                           "speeds and point, interpolated to the crossing).")
                        .def("release"),
                    quantity("surface_altitude", D::kLength,
                             "Altitude of the sea or ground surface; every run ends there. Below the window's "
                             "open_altitude.")
                        .def("0")
                        .ge(-500)
                        .le(5000)},
                   {{"window", C::kRequired}}});
  rules.push_back({"window", "Release window: opens below open_altitude and no earlier than open_min_time.",
                   {quantity("open_altitude", D::kLength, "Opening altitude; below every drogue deploy altitude.").req().ge(0),
                    quantity("open_min_time", D::kTime, "Earliest opening after drogue mortar fire.").def("0").ge(0),
                    quantity("length", D::kTime, "The window closes this long after it opened.").def("5").gt(0)},
                   {}});
  rules.push_back({"release", "Drogue release strategy: the smart drogue release flight software (src/sdr/README.md).",
                   {choice("strategy", {"time", "baseline", "modified", "predictor", "robust", "oracle"},
                           "time: at window open; baseline: minimum RSS rate (paper III.A); modified: RSS and pitch "
                           "rate (III.B); predictor: numeric predictor of the energy minimum (III.C); oracle: the "
                           "hindsight-optimal release found by trying the window on a grid (analysis only).")
                        .def("time"),
                    quantity("rate", D::kFrequency, "Flight-software rate; its period must be a whole number of steps.")
                        .def("40 Hz").ge(1).le(1000),
                    quantity("trigger_pct", D::kNone, "RSS-rate percentage below which baseline and modified release.")
                        .def("35").gt(0).lt(100),
                    quantity("pitch_band_pct", D::kNone, "Modified: pitch-rate percentage band, +-.").def("50").gt(0).le(100),
                    choice("pitch_direction", {"decreasing", "increasing"},
                           "Modified: the direction the pitch rate must be moving (src/sdr/README.md).")
                        .def("decreasing"),
                    quantity("fallback_after", D::kTime, "Modified: baseline alone after this long in the window.")
                        .def("3 s").ge(0),
                    quantity("predictor_step", D::kTime, "Predictor: time between the energies it compares (default one 40 Hz frame).").def("0.025 s").ge(0.0005).le(0.1),
                    integer("predictor_max_steps", "Predictor: bound on the march per frame.").def("2000").ge(10).le(100000),
                    quantity("predictor_march_step", D::kTime,
                             "Predictor: RK4 step of the march, rounded down to a whole number of predictor steps; "
                             "the states between are interpolated.")
                        .def("0.1 s").ge(0.0005).le(1),
                    quantity("latency_estimate", D::kTime,
                             "Predictor: the latency it biases by; -1 = the sequence's latency.").def("-1 s").ge(-1).le(1),
                    quantity("oracle_grid", D::kTime, "Oracle: spacing of the release commands tried.")
                        .def("0.025 s").ge(0.0005).le(1)},
                   {}});
  rules.push_back({"navigation", "What the flight software is told (the truth model's state seen through navigation).",
                   {choice("mode", {"perfect", "wind-unaware"},
                           "perfect: truth; wind-unaware: air data from the inertial velocity as if there were no "
                           "wind (paper IV.A), rates from truth.")
                        .def("wind-unaware"),
                    quantity("position_error_x", D::kLength, "Constant navigated position error, east.").def("0"),
                    quantity("position_error_y", D::kLength, "Constant navigated position error, north.").def("0"),
                    quantity("position_error_z", D::kLength, "Constant navigated position error, up.").def("0"),
                    quantity("velocity_error_x", D::kVelocity, "Constant navigated velocity error, east.").def("0"),
                    quantity("velocity_error_y", D::kVelocity, "Constant navigated velocity error, north.").def("0"),
                    quantity("velocity_error_z", D::kVelocity, "Constant navigated velocity error, up.").def("0")},
                   {}});
  rules.push_back({"atmosphere", "Atmosphere model.",
                   {choice("model", {"us1976"}, "U.S. Standard Atmosphere 1976.").def("us1976"),
                    quantity("temperature_offset", D::kTemperature, "Added to the standard temperature.").def("0").ge(-100).le(100),
                    quantity("density_scale", D::kNone, "Multiplies the density.").def("1").gt(0)},
                   {}});
  rules.push_back({"wind", "Mean wind profile, linear between points.",
                   {quantity("speed_scale", D::kNone, "Multiplies every profile speed.").def("1").ge(0),
                    quantity("direction_offset", D::kAngle, "Added to every direction.").def("0"),
                    quantity("shear", D::kFrequency, "Extra d|V|/dz above the lowest point.").def("0")},
                   {{"point", C::kList}}});
  rules.push_back({"point", "One wind profile point. LIST; altitudes strictly increasing.",
                   {quantity("altitude", D::kLength, "Geometric altitude.").req(),
                    quantity("speed", D::kVelocity, "Wind speed.").req().ge(0),
                    quantity("direction", D::kAngle, "Where the wind comes FROM, clockwise from north.").req()},
                   {}});
  rules.push_back({"turbulence", "Dryden turbulence (MIL-F-8785C).",
                   {choice("intensity", {"none", "light", "moderate", "severe"}, "Sets sigma.").def("none"),
                    quantity("sigma", D::kVelocity, "-1 = from intensity; > 0 overrides it.").def("-1").ge(-1),
                    quantity("length_scale", D::kLength, "L_u = L_v = L_w.").def("533.4").gt(0)},
                   {}});
  rules.push_back({"initial", "Capsule state at the start of the run (before drogue mortar fire).",
                   {quantity("altitude", D::kLength, "Geometric altitude; at or above every deploy altitude.").req(),
                    quantity("speed", D::kVelocity, "Air-relative speed.").req().gt(0),
                    quantity("flight_path", D::kAngle, "Flight-path angle of the inertial velocity, negative down.")
                        .req()
                        .ge(-90)
                        .le(90),
                    quantity("heading", D::kAngle, "Of the inertial velocity, clockwise from north.").def("0"),
                    quantity("alpha", D::kAngle, "Angle of attack.").req(),
                    quantity("beta", D::kAngle, "Sideslip.").def("0"),
                    quantity("bank", D::kAngle, "Bank angle phi (eq. 2).").def("0")},
                   {{"rates", C::kOptional}}});
  rules.push_back({"rates", "Initial body rates.",
                   {quantity("p", D::kAngularRate, "Roll rate.").req(), quantity("q", D::kAngularRate, "Pitch rate.").req(),
                    quantity("r", D::kAngularRate, "Yaw rate.").req()},
                   {}});
  rules.push_back({"failure", "A failed canopy. LIST.",
                   {text("parachute", "Name of the parachute.").req(),
                    integer("index", "Which canopy, 0-based, below the parachute's count.").req().ge(0),
                    choice("mode", {"no_deploy", "riser_break", "reefing_cut_fails", "late_disreef"},
                           "no_deploy: the canopy never leaves the capsule; riser_break: its riser breaks the first "
                           "time its tension reaches `load`; reefing_cut_fails: the reefing-line cutter that starts "
                           "`stage` never fires, so the canopy stays reefed at the stage before; late_disreef: `stage` "
                           "begins `delay` later than its timer says.")
                        .def("no_deploy"),
                    quantity("load", D::kForce, "riser_break: the tension that breaks the riser (required there).").gt(0),
                    integer("stage", "reefing_cut_fails, late_disreef: the stage, 1-based, at least 2 (stage 1 begins at "
                                     "line stretch, with no cutter), up to the parachute's stage count (required there).")
                        .ge(2),
                    quantity("delay", D::kTime, "late_disreef: how much later the stage begins (required there).").gt(0)},
                   {}});
  rules.push_back({"impose",
                   "Analysis (riser-contact stress cases): at the first EVENT, turn the capsule by the least "
                   "rotation that gives these air angles and set these body rates; what is not written is kept. "
                   "chutesim stress sweeps them from here.",
                   {choice("event", {"start", "drogue_mortar", "drogue_line_stretch", "release", "bag_extraction", "main_line_stretch"},
                           "When: drogue_mortar is before the first drogue fires, release is the physical release, bag_extraction and main_line_stretch the first. At a line stretch the turn moves the capsule under its deployed riser lines.")
                        .req(),
                    quantity("alpha", D::kAngle, "Angle of attack, eq. 9 (180 deg: heat shield forward)."),
                    quantity("beta", D::kAngle, "Sideslip, eq. 9."),
                    quantity("p", D::kAngularRate, "Roll rate."),
                    quantity("q", D::kAngularRate, "Pitch rate."),
                    quantity("r", D::kAngularRate, "Yaw rate.")},
                   {}});
  rules.push_back({"integration", "Physics step and recording.",
                   {quantity("step", D::kTime, "Physics step.").req().ge(1e-4).le(0.02),
                    integer("record_every", "Record every Nth step; max_time / (step * record_every) <= 5e6 rows.")
                        .req()
                        .ge(1)
                        .le(100000)},
                   {}});
  rules.push_back({"gravity", "Uniform gravity.",
                   {quantity("value", D::kAcceleration, "Acceleration of gravity.").req().ge(0).le(30)},
                   {}});
  // The draw's parameters take the dimension of the path (dimensionless in scale mode), which the
  // table cannot know, so they are text here and parsed as quantities by the builder.
  rules.push_back({"dispersion",
                   "A Monte Carlo dispersion of one input, drawn per case (see the Dispersions section). At most 256, "
                   "applied in order; each path at most once. An override's dispersion of a path replaces the base's "
                   "whole; the others are kept.",
                   {text("path", "What to disperse, e.g. vehicle.mass, parachute.drogue.stage.2.drag_area.").req(),
                    choice("distribution", {"normal", "truncated_normal", "uniform", "choice"}, "Distribution of the draw.")
                        .req(),
                    choice("mode", {"add", "scale", "set"},
                           "add: nominal + draw; scale: nominal * draw (dimensionless); set: the draw.")
                        .def("add"),
                    text("mean", "Mean of the draw (normal, truncated_normal); default 0 (add), 1 (scale); required for set."),
                    text("sigma", "Standard deviation of the (untruncated) draw: >= 0 for normal, > 0 for truncated_normal."),
                    text("min", "Lower bound of the draw (truncated_normal, uniform)."),
                    text("max", "Upper bound of the draw (truncated_normal, uniform), > min."),
                    text("values", "choice: comma-separated, equally likely values of the draw."),
                    text("unit", "Unit of the values written without one; default: the path's default unit.")},
                   {}});
  return rules;
}

}  // namespace

std::string_view defaultUnitFor(Dimension d) {
  switch (d) {
    case Dimension::kAngle: return "deg";
    case Dimension::kAngularRate: return "deg/s";
    case Dimension::kFrequency: return "1/s";
    default: return siUnit(d);
  }
}

AttributeRule AttributeRule::req() const {
  AttributeRule r = *this;
  r.required = true;
  return r;
}
AttributeRule AttributeRule::def(std::string_view value) const {
  AttributeRule r = *this;
  r.default_value = value;
  return r;
}
AttributeRule AttributeRule::gt(double v) const {
  AttributeRule r = *this;
  r.min = v;
  r.min_open = true;
  return r;
}
AttributeRule AttributeRule::ge(double v) const {
  AttributeRule r = *this;
  r.min = v;
  r.min_open = false;
  return r;
}
AttributeRule AttributeRule::lt(double v) const {
  AttributeRule r = *this;
  r.max = v;
  r.max_open = true;
  return r;
}
AttributeRule AttributeRule::le(double v) const {
  AttributeRule r = *this;
  r.max = v;
  r.max_open = false;
  return r;
}

bool AttributeRule::hasRange() const { return std::isfinite(min) || std::isfinite(max); }

std::string AttributeRule::rangeText(double scale, std::string_view unit) const {
  // scale converts a bound in default_unit into the unit being shown.
  std::string suffix;
  if (!unit.empty() && unit != "1") suffix.append(" ").append(unit);
  const bool lo = std::isfinite(min);
  const bool hi = std::isfinite(max);
  if (lo && hi) {
    return std::string("in ") + (min_open ? "(" : "[") + formatBound(min * scale) + ", " +
           formatBound(max * scale) + (max_open ? ")" : "]") + suffix;
  }
  if (lo) return std::string(min_open ? "> " : ">= ") + formatBound(min * scale) + suffix;
  if (hi) return std::string(max_open ? "< " : "<= ") + formatBound(max * scale) + suffix;
  return "any value";
}

const AttributeRule* ElementRule::attribute(std::string_view name) const {
  for (const auto& a : attributes) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const ChildRule* ElementRule::child(std::string_view child_tag) const {
  for (const auto& c : children) {
    if (c.tag == child_tag) return &c;
  }
  return nullptr;
}

bool ElementRule::acceptsUnit() const {
  for (const auto& a : attributes) {
    if (a.kind == ValueKind::kQuantity && a.dimension != Dimension::kNone) return true;
  }
  return false;
}

std::string ElementRule::allowedAttributes() const {
  std::string out;
  for (const auto& a : attributes) {
    if (!out.empty()) out += ", ";
    out += a.name;
  }
  if (acceptsUnit()) out += out.empty() ? "unit" : ", unit";
  return out.empty() ? "none" : out;
}

std::string ElementRule::allowedChildren() const {
  std::string out;
  for (const auto& c : children) {
    if (!out.empty()) out += ", ";
    out += c.tag;
  }
  return out.empty() ? "none" : out;
}

const std::vector<ElementRule>& grammarRules() {
  static const std::vector<ElementRule> rules = buildRules();
  return rules;
}

const ElementRule& sceneRule() { return grammarRules().front(); }

const ElementRule* findElementRule(std::string_view tag) {
  for (const auto& r : grammarRules()) {
    if (r.tag == tag) return &r;
  }
  return nullptr;
}

bool isListCount(ChildCount c) { return c == ChildCount::kList || c == ChildCount::kListRequired; }
bool isNamedCount(ChildCount c) { return c == ChildCount::kNamed || c == ChildCount::kNamedRequired; }

}  // namespace chutesim
