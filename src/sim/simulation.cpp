#include "sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "aero/dryden_turbulence.h"
#include "core/air_angles.h"
#include "core/splitmix64.h"
#include "physics/physics_world.h"
#include "physics/snatch_timing.h"
#include "sim/canopy.h"
#include "sim/flight_software.h"
#include "core/number_format.h"

namespace chutesim {
namespace {

long long ticksFor(double seconds, double h) { return std::llround(seconds / h); }

// A stream seed per component, derived from the case seed (DESIGN.md convention 7): the
// splitmix64 finaliser of seed ^ a fixed tag.
std::uint64_t componentSeed(std::uint64_t seed, std::uint64_t tag) {
  return splitMix64Finalise(seed ^ (tag * kSplitMix64Gamma));
}
constexpr std::uint64_t kTurbulenceTag = 1;

// Body-to-world attitude that puts the air-relative velocity at (alpha, beta) with bank phi about
// it (eq. 2). The freestream frame has x along the velocity and z toward the local down, as far as
// the velocity allows.
Quat attitudeFromAirAngles(const Vec3& v_air_world, double alpha, double beta, double phi) {
  const Vec3 x = v_air_world.normalized();
  Vec3 down = Vec3(0, 0, -1) - x * x.dot(Vec3(0, 0, -1));
  if (down.norm() < 1e-6) down = Vec3(0, 1, 0) - x * x.dot(Vec3(0, 1, 0));  // vertical flight
  const Vec3 z = down.normalized();
  Mat3 world_from_fs;
  world_from_fs.col(0) = x;
  world_from_fs.col(1) = z.cross(x);
  world_from_fs.col(2) = z;
  const Mat3 world_from_body = world_from_fs * freestreamToBody(phi, alpha, beta).transpose();
  return Quat(world_from_body).normalized();
}

// Canopy inertia: a solid sphere of the inflated radius. Risers attach at the centre of mass, so
// the canopy's attitude does not feed back on the capsule; the inertia only keeps Bullet well posed.
Mat3 canopyInertia(const ParachuteSpec& spec, double mass) {
  const double r = std::max(0.5 * spec.nominal_diameter_m * spec.inflated_diameter_ratio, 0.2);
  return Mat3::Identity() * (0.4 * mass * r * r);
}

RiserParams riserParams(const ParachuteSpec& spec) {
  return RiserParams{spec.riser.length_m, spec.riser.stiffness_Npm, spec.riser.damping_Nspm, spec.riser.twist_arm_m};
}

// A riser of the parachute between body-fixed points, as a line when the scene says so. A line
// starts in the bag at end B (the canopy's pack, or the main's bag) and pays out as it leaves.
int addParachuteRiser(PhysicsWorld& world, int a, const Vec3& r_a, int b, const ParachuteSpec& spec) {
  if (!spec.riser.line) return world.addRiser(a, r_a, b, Vec3::Zero(), riserParams(spec));
  const RiserSpec::Line& l = *spec.riser.line;
  RiserLineParams p;
  p.riser = riserParams(spec);
  p.segments = l.segments;
  p.mass_per_length_kgpm = l.mass_per_length_kgpm;
  p.radius_m = 0.5 * l.thickness_m;
  p.friction = l.friction;
  p.drag_diameter_m = l.drag_width_m;
  p.drag_coefficient = l.drag_coefficient;
  p.stowed = true;
  return world.addRiserLine(a, r_a, b, Vec3::Zero(), p);
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

std::string_view outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted: return "completed";
    case Outcome::kNumericFault: return "numeric_fault";
    case Outcome::kTimedOut: return "timed_out";
  }
  return "?";
}

Simulation::Simulation(const Model& model, const RunOptions& options)
    : m_model(model), m_options(options), m_navigation(navigationConfig(model.scene)) {
  const ScenarioSpec& scene = model.scene;
  m_h = scene.integration.step_s;
  const double per_second = std::round(1.0 / m_h);
  if (std::abs(per_second * m_h - 1.0) < 1e-12) m_ticks_per_second = static_cast<long long>(per_second);
  m_world = DeepPtr(std::make_unique<PhysicsWorld>(scene.gravity_mps2));
  m_turbulence = DeepPtr(std::make_unique<DrydenTurbulence>(scene.turbulence, componentSeed(options.seed, kTurbulenceTag)));
  m_result.seed = options.seed;
  if (options.ride) {
    if (options.sink || options.snapshots) throw std::invalid_argument("a shared ride records no time series");
    m_result.strategy = "ride";
    for (const std::string& name : options.ride_strategies) {
      FlightSoftwareSlot slot;
      slot.name = name;
      slot.strategy = DeepPtr(makeStrategy(model, name));
      if (!slot.strategy) throw std::invalid_argument("no flight-software strategy '" + name + "' to ride");
      m_slots.push_back(std::move(slot));
    }
  } else if (options.release_offset_s >= 0) {
    m_result.strategy = "scheduled";
  } else {
    m_result.strategy = scene.release.strategy;
    FlightSoftwareSlot slot;
    slot.name = scene.release.strategy;
    slot.strategy = DeepPtr(makeStrategy(model, scene.release.strategy));
    if (slot.strategy) m_slots.push_back(std::move(slot));
  }
  m_sdr_ticks = std::max<long long>(1, ticksFor(1.0 / scene.release.rate_hz, m_h));

  // The capsule: inertial velocity from flight-path angle and heading, attitude from the air angles.
  const InitialStateSpec& init = scene.initial;
  const Vec3 dir(std::cos(init.flight_path_rad) * std::sin(init.heading_rad),
                 std::cos(init.flight_path_rad) * std::cos(init.heading_rad), std::sin(init.flight_path_rad));
  const Vec3 wind = model.wind.at(init.altitude_m);
  const Vec3 v_air = init.speed_mps * dir;
  BodyDesc capsule;
  capsule.mass_kg = scene.vehicle.mass_kg;
  capsule.inertia_kgm2 = scene.vehicle.inertia_kgm2;
  capsule.position_m = Vec3(0, 0, init.altitude_m);
  capsule.orientation = attitudeFromAirAngles(v_air, init.alpha_rad, init.beta_rad, init.bank_rad);
  capsule.velocity_mps = v_air + wind;
  capsule.omega_body_radps = init.rates_radps;
  m_capsule = m_world->addBody(capsule);
  if (model.capsule_contact) {
    // The surface is in the structural frame; the body's origin is the CG, its axes the same.
    m_world->addContactShape(m_capsule, model.capsule_contact, -scene.vehicle.cg());
    m_contacts = ContactRecorder(model.capsule_contact->zoneNames());
  }

  buildCanopies();
  sampleCapsule();
  if (!m_options.impose) m_options.impose = scene.impose;
  if (m_options.impose && !isImposableEvent(m_options.impose->event)) {
    throw std::invalid_argument("no event '" + m_options.impose->event + "' to impose a state at");
  }
  imposeAt("start");

  if (m_options.sink) {
    std::vector<std::string> names = {"t_s",      "alt_m",     "x_m",       "y_m",           "vx_mps",
                                      "vy_mps",   "vz_mps",    "speed_mps", "mach",          "qbar_Pa",
                                      "alpha_deg", "beta_deg", "alpha_total_deg", "p_dps",   "q_dps",
                                      "r_dps",    "quat_w",    "quat_x",    "quat_y",        "quat_z",
                                      "energy_J", "nav_alpha_deg", "nav_beta_deg", "nav_qbar_Pa",
                                      "sdr_rss_pct", "sdr_pitch_pct", "sdr_t_go_s", "sdr_energy_now_J",
                                      "sdr_energy_min_J"};
    for (const Canopy& c : m_canopies) names.push_back("T_" + c.label + "_N");
    for (const Canopy& c : m_canopies) names.push_back("CdS_" + c.label + "_m2");
    m_options.sink->columns(names);
  }
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation::Simulation(const Simulation&) = default;

void Simulation::requireBranchPoint() const {
  if (!m_options.ride || !(m_at_branch || m_finished)) throw std::logic_error("branch() needs a ride at its branch point");
}

Simulation Simulation::branch(const std::string& strategy) const {
  requireBranchPoint();
  Simulation b(*this);
  b.m_slots.clear();
  for (const FlightSoftwareSlot& slot : m_slots) {
    if (slot.name == strategy) b.m_slots.push_back(slot);
  }
  if (b.m_slots.empty()) throw std::invalid_argument("strategy '" + strategy + "' did not ride");
  b.m_result.strategy = strategy;
  b.adoptFlightSoftware();
  return b;
}

Simulation Simulation::branchScheduled(double release_offset_s, bool end_at_main_inflation) const {
  requireBranchPoint();
  Simulation b(*this);
  b.m_slots.clear();
  b.m_options.release_offset_s = release_offset_s;
  b.m_options.end_at_main_inflation = end_at_main_inflation;
  b.m_result.strategy = "scheduled";
  b.adoptFlightSoftware();
  return b;
}

// A branch becomes a straight run: its strategy's held event goes to its place in the log, and a
// case that ended before its branch point reports its own strategy's counts.
void Simulation::adoptFlightSoftware() {
  m_options.ride = false;
  m_at_branch = false;
  for (FlightSoftwareSlot& slot : m_slots) {
    if (slot.held_event_index >= 0) {
      m_result.events.insert(m_result.events.begin() + slot.held_event_index, slot.held_event);
      slot.held_event_index = -1;
    }
  }
  if (m_finished) countFrames();
}

void Simulation::countFrames() {
  m_result.sdr_frames = m_slots.empty() ? 0 : m_slots.front().frames;
  m_result.sdr_invalid_frames = m_slots.empty() ? 0 : m_slots.front().invalid_frames;
}

void Simulation::buildCanopies() {
  const ScenarioSpec& scene = m_model.scene;
  for (const ParachuteSpec& spec : scene.parachutes) {
    for (size_t i = 0; i < spec.attach_m.size(); ++i) {
      Canopy c;
      c.spec = &spec;
      c.index = static_cast<int>(i);
      c.label = spec.name + "_" + std::to_string(i + 1);
      c.attach_body = spec.attach_m[i] - scene.vehicle.cg();
      c.inflation = CanopyInflation(spec.stages, spec.nominal_diameter_m, spec.packed_drag_area_m2);
      c.drag_area_m2 = spec.packed_drag_area_m2;
      c.stage_loads.resize(spec.stages.size());
      for (size_t k = 0; k < spec.stages.size(); ++k) c.stage_loads[k].drag_area_m2 = spec.stages[k].drag_area_m2;
      for (const FailureSpec& f : scene.failures) {
        if (f.parachute == spec.name && f.index == c.index) c.phase = CanopyPhase::kFailed;
      }
      m_canopies.push_back(std::move(c));
    }
  }
  // Each main knows its pilot: the pilot of the same index among the parachute it names.
  for (Canopy& main : m_canopies) {
    if (main.spec->kind != ParachuteKind::kMain) continue;
    for (size_t j = 0; j < m_canopies.size(); ++j) {
      if (m_canopies[j].spec->name == main.spec->extracted_by && m_canopies[j].index == main.index) {
        main.pilot = static_cast<int>(j);
      }
    }
  }
}

// Time is the integer tick over the whole number of ticks per second when the step is 1/N s
// (the usual case), so that 0.002 s steps give t = 62.806 exactly as printed, not 62.806000000000004.
double Simulation::time() const {
  if (m_ticks_per_second > 0) return static_cast<double>(m_tick) / static_cast<double>(m_ticks_per_second);
  return static_cast<double>(m_tick) * m_h;
}

bool isImposableEvent(const std::string& event) {
  return event == "start" || event == "drogue_mortar" || event == "drogue_line_stretch" || event == "release" || event == "bag_extraction" ||
         event == "main_line_stretch";
}

void Simulation::addEvent(const std::string& name, const std::string& subject, const std::string& detail) {
  m_result.events.push_back(Event{time(), name, subject, m_sample.altitude(), detail});
}

// Called as an event is about to happen, before anything is built or recorded for it, so that the
// event proceeds from the imposed state (a bag leaves the turned capsule's attach point, the release
// records the imposed angles).
void Simulation::imposeAt(const std::string& event) {
  if (m_options.impose && !m_imposed && m_options.impose->event == event) imposeState();
}

// The least rotation of the body that turns the freestream to the imposed angles: the body-axes
// direction of the air-relative velocity moves from where it is to freestreamDirection(alpha, beta).
void Simulation::imposeState() {
  const ImposeSpec& want = *m_options.impose;
  m_imposed = true;
  const BodyState st = m_world->body(m_capsule);
  const AirAngles now = airAnglesFromBodyVelocity(m_sample.air_velocity_body);
  const double alpha = std::isnan(want.alpha_rad) ? now.alpha_rad : want.alpha_rad;
  const double beta = std::isnan(want.beta_rad) ? now.beta_rad : want.beta_rad;
  Quat q = st.orientation;
  if (now.speed_mps > 0) {
    const Vec3 from = freestreamDirection(alpha, beta), to = m_sample.air_velocity_body / now.speed_mps;
    q = (st.orientation * Quat::FromTwoVectors(from, to)).normalized();
  }
  Vec3 rates = st.omega_body();
  for (int i = 0; i < 3; ++i) {
    if (!std::isnan(want.rates_radps[i])) rates[i] = want.rates_radps[i];
  }
  m_world->setBodyState(m_capsule, q, st.velocity_mps, rates);
  sampleCapsule();
  addEvent("imposed_state", "", "alpha " + formatNumber(m_sample.alpha_rad * kRadToDeg) + " deg, beta " +
                                    formatNumber(m_sample.beta_rad * kRadToDeg) + " deg, p q r " +
                                    formatNumber(rates.x() * kRadToDeg) + " " + formatNumber(rates.y() * kRadToDeg) +
                                    " " + formatNumber(rates.z() * kRadToDeg) + " deg/s");
}

void Simulation::sampleCapsule() {
  const BodyState st = m_world->body(m_capsule);
  CapsuleSample& s = m_sample;
  s.t_s = time();
  s.position_m = st.position_m;
  s.velocity_mps = st.velocity_mps;
  s.attitude = st.orientation;
  s.rates_body_radps = st.omega_body();
  const AirState air = m_model.atmosphere.at(st.position_m.z());
  s.density_kgpm3 = air.density_kgpm3;
  s.speed_of_sound_mps = air.speed_of_sound_mps;
  s.wind_mean_mps = m_model.wind.at(st.position_m.z());
  const Vec3 air_velocity = st.velocity_mps - (s.wind_mean_mps + m_gust);
  s.air_velocity_body = st.orientation.conjugate() * air_velocity;
  const AirAngles angles = airAnglesFromBodyVelocity(s.air_velocity_body);
  s.alpha_rad = angles.alpha_rad;
  s.beta_rad = angles.beta_rad;
  s.alpha_total_rad = angles.alpha_total_rad;
  s.airspeed_mps = angles.speed_mps;
  s.mach = s.airspeed_mps / air.speed_of_sound_mps;
  s.qbar_Pa = 0.5 * air.density_kgpm3 * s.airspeed_mps * s.airspeed_mps;
  s.energy_J = sdr::rotationalEnergy(m_model.energy, s.qbar_Pa, s.alpha_rad, s.beta_rad,
                                     s.rates_body_radps.y(), s.rates_body_radps.z());
}

void Simulation::fireMortar(Canopy& c) {
  if (c.spec->kind == ParachuteKind::kDrogue) imposeAt("drogue_mortar");
  // The pack leaves the attach point at the mortar speed relative to the capsule; the capsule takes
  // the reaction impulse at the same point (momentum is conserved).
  const BodyState cap = m_world->body(m_capsule);
  const Vec3 dir = cap.orientation * c.spec->mortar_direction.normalized();
  BodyDesc pack;
  pack.mass_kg = c.spec->canopy_mass_kg;
  pack.inertia_kgm2 = canopyInertia(*c.spec, pack.mass_kg);
  pack.position_m = cap.pointPosition(c.attach_body);
  pack.velocity_mps = cap.pointVelocity(c.attach_body) + c.spec->mortar_speed_mps * dir;
  c.body = m_world->addBody(pack);
  m_world->applyImpulse(m_capsule, -pack.mass_kg * c.spec->mortar_speed_mps * dir, c.attach_body);
  c.riser = addParachuteRiser(*m_world, m_capsule, c.attach_body, c.body, *c.spec);
  c.phase = CanopyPhase::kDeploying;
  addEvent("mortar_fire", c.label);
  // A pilot's own lines are short: it starts inflating as it leaves the mortar.
  if (c.spec->kind == ParachuteKind::kMainPilot) {
    c.inflation.start(time(), m_sample.airspeed_mps);
    c.phase = CanopyPhase::kInflating;
  }
}

void Simulation::extractBag(Canopy& main) {
  imposeAt("bag_extraction");
  Canopy& pilot = m_canopies[static_cast<size_t>(main.pilot)];
  const BodyState cap = m_world->body(m_capsule);
  BodyDesc bag;
  bag.mass_kg = main.spec->canopy_mass_kg;
  bag.inertia_kgm2 = canopyInertia(*main.spec, bag.mass_kg);
  bag.position_m = cap.pointPosition(main.attach_body);
  bag.velocity_mps = cap.pointVelocity(main.attach_body);
  main.body = m_world->addBody(bag);
  // Re-rig: the pilot now pulls the bag; the main riser runs from the capsule to the bag.
  m_world->removeRiser(pilot.riser);
  m_contacts.closeRiser(pilot.label);
  pilot.riser = addParachuteRiser(*m_world, main.body, Vec3::Zero(), pilot.body, *pilot.spec);
  main.riser = addParachuteRiser(*m_world, m_capsule, main.attach_body, main.body, *main.spec);
  main.phase = CanopyPhase::kDeploying;
  addEvent("bag_extraction", main.label);
  if (m_result.bag_extraction_time_s < 0) {
    m_result.bag_extraction_time_s = time();
    m_result.alpha_at_bag_extraction_deg = m_sample.alpha_rad * kRadToDeg;
    m_result.beta_at_bag_extraction_deg = m_sample.beta_rad * kRadToDeg;
  }
}

void Simulation::commandRelease(sdr::ReleaseReason reason) {
  if (m_result.release_command_time_s >= 0) return;
  m_result.release_command_time_s = time();
  m_result.release_reason = m_options.release_offset_s >= 0 && reason == sdr::ReleaseReason::kNone
                                ? "scheduled"
                                : sdr::reasonName(reason);
  m_release_tick = m_tick + ticksFor(m_model.scene.sequence.release_latency_s, m_h);
  addEvent("release_command", "", m_result.strategy + ": " + m_result.release_reason);
}

void Simulation::releaseDrogues() {
  imposeAt("release");
  for (Canopy& c : m_canopies) {
    if (c.spec->kind != ParachuteKind::kDrogue || c.riser < 0) continue;
    m_world->removeRiser(c.riser);
    m_contacts.closeRiser(c.label);
    c.phase = CanopyPhase::kReleased;
  }
  const CapsuleSample& s = m_sample;
  m_result.release_time_s = time();
  m_result.release_altitude_m = s.altitude();
  m_result.release_alpha_deg = s.alpha_rad * kRadToDeg;
  m_result.release_beta_deg = s.beta_rad * kRadToDeg;
  m_result.release_alpha_total_deg = s.alpha_total_rad * kRadToDeg;
  m_result.release_p_dps = s.rates_body_radps.x() * kRadToDeg;
  m_result.release_q_dps = s.rates_body_radps.y() * kRadToDeg;
  m_result.release_r_dps = s.rates_body_radps.z() * kRadToDeg;
  m_result.release_qbar_Pa = s.qbar_Pa;
  m_result.release_speed_mps = s.airspeed_mps;
  m_result.energy_at_release_J = s.energy_J;
  m_result.min_alpha_total_deg = s.alpha_total_rad * kRadToDeg;
  m_result.min_alpha_total_time_s = time();
  addEvent("release", "");
  m_phase = FlightPhase::kFreeFlight;
  if (m_model.scene.sequence.end == RunEnd::kRelease) {
    m_end_tick = m_tick + ticksFor(m_model.scene.sequence.run_after_release_s, m_h);
  }
  // The main pilots are mortar deployed at release (paper, section I).
  for (Canopy& c : m_canopies) {
    if (c.phase == CanopyPhase::kStowed && c.spec->trigger == DeployTrigger::kRelease) fireMortar(c);
  }
}

void Simulation::runSequence() {
  const double t = time();
  for (Canopy& c : m_canopies) {
    switch (c.phase) {
      case CanopyPhase::kStowed:
        if (c.spec->trigger == DeployTrigger::kAltitude && m_sample.altitude() < c.spec->deploy_altitude_m) {
          fireMortar(c);
          if (m_drogue_mortar_time_s < 0) {
            m_drogue_mortar_time_s = t;
            m_phase = FlightPhase::kDrogueDeploy;
          }
        } else if (c.spec->trigger == DeployTrigger::kExtraction && c.pilot >= 0) {
          const Canopy& pilot = m_canopies[static_cast<size_t>(c.pilot)];
          if (pilot.riser >= 0 && m_world->riser(pilot.riser).taut) extractBag(c);
        }
        break;
      case CanopyPhase::kDeploying:
        // Line stretch: the riser reaches its length; the first stage starts filling.
        if (m_world->riser(c.riser).length_m >= c.spec->riser.length_m) {
          if (c.spec->kind == ParachuteKind::kDrogue) imposeAt("drogue_line_stretch");
          if (c.spec->kind == ParachuteKind::kMain) imposeAt("main_line_stretch");
          const BodyMotion st = m_world->motion(c.body);
          const Vec3 v_rel = st.velocity_mps - (m_model.wind.at(st.position_m.z()) + m_gust);
          c.inflation.start(t, v_rel.norm());
          c.phase = CanopyPhase::kInflating;
          addEvent("line_stretch", c.label);
          if (c.spec->kind == ParachuteKind::kDrogue && m_phase == FlightPhase::kDrogueDeploy) {
            m_phase = FlightPhase::kDrogueRide;
            m_sdr_running = true;  // the flight software watches the ride from the first line stretch
          }
          if (c.spec->kind == ParachuteKind::kMain && m_result.main_inflation_start_s < 0) {
            m_result.main_inflation_start_s = t;
            m_result.main_inflation_reached = true;
            m_result.free_flight_s = t - m_result.release_time_s;
            m_phase = FlightPhase::kMainInflation;
          }
        }
        break;
      default:
        break;
    }
  }

  runFlightSoftware();
  if (m_tick == m_release_tick) releaseDrogues();
}

// The window's opening rule on a flight-software tick: below its altitude, no earlier than its time
// after mortar fire. The window opens on the first such frame once the flight software runs; a ride
// branches at the first such tick, which is never later.
bool Simulation::windowOpeningDue() const {
  const WindowSpec& window = m_model.scene.sequence.window;
  return m_tick % m_sdr_ticks == 0 && m_result.window_open_time_s < 0 && m_drogue_mortar_time_s >= 0 &&
         m_sample.altitude() < window.open_altitude_m && time() - m_drogue_mortar_time_s >= window.open_min_time_s;
}

// The flight software's frame (DESIGN.md convention 5: an integer rate group). It opens the release
// window (below its altitude, no earlier than its time after mortar fire), closes it, and asks the
// strategy, through navigation, whether to release. An imposed release time (the oracle) replaces
// the strategy and acts at physics-tick resolution.
void Simulation::runFlightSoftware() {
  const WindowSpec& window = m_model.scene.sequence.window;
  const bool frame = m_sdr_running && m_tick % m_sdr_ticks == 0;
  const bool imposed = m_options.release_offset_s >= 0;
  if (frame) {
    if (windowOpeningDue()) {
      m_result.window_open_time_s = time();
      m_result.window_open_altitude_m = m_sample.altitude();
      m_window_open_tick = m_tick;
      m_window_close_tick = m_tick + ticksFor(window.length_s, m_h);
      addEvent("window_open", "");
      if (m_phase == FlightPhase::kDrogueRide || m_phase == FlightPhase::kDrogueDeploy) m_phase = FlightPhase::kWindow;
    }
  }
  if (m_tick == m_window_close_tick) {
    addEvent("window_close", "");
    // The executive's backstop: release is forced at window close whatever the strategy said.
    commandRelease(sdr::ReleaseReason::kForcedAtClose);
  }
  if (m_result.release_command_time_s >= 0) return;
  // Navigation on every frame, imposed release or not, so the recorder (and the predictor
  // benchmark that reads it) sees what the flight software would.
  if (frame) {
    m_last_nav = navigatedState();
    m_nav_known = true;
  }
  if (imposed) {
    if (m_window_open_tick >= 0 && m_tick >= m_window_open_tick + ticksFor(m_options.release_offset_s, m_h)) {
      commandRelease(sdr::ReleaseReason::kNone);
    }
    return;
  }
  if (!frame || m_slots.empty()) return;
  const sdr::NavState& nav = m_last_nav;
  for (FlightSoftwareSlot& slot : m_slots) {
    const sdr::Decision d = slot.strategy->step(nav);
    slot.last_decision = d;
    ++slot.frames;
    if (nav.window.open) countConditions(d.telemetry, nav.window.time_since_open_s);
    if ((d.events & sdr::kEventInvalidInput) && slot.invalid_frames++ == 0) {
      const Event e{time(), "sdr_invalid_input", "", m_sample.altitude(), "navigated state out of range; frame ignored"};
      if (m_options.ride) {
        slot.held_event_index = static_cast<long long>(m_result.events.size());
        slot.held_event = e;
      } else {
        m_result.events.push_back(e);
      }
    }
    // A ride stops before its window opens, so only a straight run (one slot) gets here with it open.
    if (d.release && nav.window.open) commandRelease(d.reason);
  }
}

// How often the release conditions held in the open window (case_result.h). Only a straight run
// (one slot) flies with the window open.
void Simulation::countConditions(const sdr::Telemetry& t, double since_open_s) {
  ++m_result.sdr_window_frames;
  if (t.rss_condition) ++m_result.sdr_rss_frames;
  if (t.pitch_condition) ++m_result.sdr_pitch_frames;
  if (t.rss_condition && t.pitch_condition) {
    ++m_result.sdr_both_frames;
    if (m_result.sdr_first_both_s < 0) m_result.sdr_first_both_s = since_open_s;
  }
}

// The truth seen as the flight software sees it, with the window's status.
sdr::NavState Simulation::navigatedState() const {
  const BodyState st = m_world->body(m_capsule);
  NavTruth truth;
  truth.t_s = time();
  truth.position_m = st.position_m;
  truth.velocity_mps = st.velocity_mps;
  truth.attitude = st.orientation;
  truth.rates_body_radps = m_sample.rates_body_radps;
  truth.air_motion_mps = m_sample.wind_mean_mps + m_gust;
  truth.density_kgpm3 = m_sample.density_kgpm3;
  sdr::NavState nav = m_navigation.navigate(truth);
  if (m_window_open_tick >= 0) {
    nav.window.open = true;
    nav.window.time_since_open_s = static_cast<double>(m_tick - m_window_open_tick) * m_h;
    nav.window.time_to_close_s = static_cast<double>(m_window_close_tick - m_tick) * m_h;
  }
  return nav;
}

void Simulation::applyForces() {
  const double t = time();
  m_gust = m_turbulence->step(m_h, m_sample.airspeed_mps);
  // Riser lines' nodes see the air at the capsule (they span tens of metres: the same air). The
  // contact shape exists exactly when a riser is a line (sim/model.cpp), and testing it costs no
  // walk over the scene in the step.
  if (m_model.capsule_contact) m_world->setAir(m_sample.density_kgpm3, m_sample.wind_mean_mps + m_gust);
  // Capsule: table aerodynamics about the CG, from the air-relative velocity (eq. 7 in full).
  {
    // The capsule has not moved since it was sampled (a mortar's impulse changes only its
    // velocity), so the air at its altitude is the sample's; the velocity is read afresh.
    const BodyState st = m_world->body(m_capsule);
    const Vec3 v_air = st.velocity_mps - (m_sample.wind_mean_mps + m_gust);
    const Wrench w = m_model.aero.loads(st.orientation.conjugate() * v_air, st.omega_body(),
                                        m_sample.density_kgpm3, m_sample.speed_of_sound_mps);
    m_world->applyForce(m_capsule, st.orientation * w.force);
    m_world->applyTorque(m_capsule, st.orientation * w.moment);
  }
  // Canopies: drag along their own air-relative velocity (so the attach-point damping of eq. 1
  // emerges), and the apparent mass of the air they carry.
  for (Canopy& c : m_canopies) {
    if (c.body < 0) continue;
    const BodyMotion st = m_world->motion(c.body);
    const double alt = st.position_m.z();
    const AirState air = m_model.atmosphere.at(alt);
    const Vec3 v_rel = st.velocity_mps - (m_model.wind.at(alt) + m_gust);
    const double speed = v_rel.norm();
    const int stage_before = c.inflation.stage();
    c.drag_area_m2 = c.inflation.dragArea(t, speed);
    if (c.inflation.stage() != c.loads_stage) {
      // A stage begins (line stretch or disreef): its opening load is referred to the q of the
      // forebody (the capsule) then, as opening-load factors are (Knacke, ch. 5).
      c.loads_stage = c.inflation.stage();
      c.stage_loads[static_cast<size_t>(c.loads_stage)].qbar_Pa = m_sample.qbar_Pa;
    }
    if (c.inflation.stage() != stage_before && stage_before >= 0) {
      addEvent("disreef", c.label, "stage " + std::to_string(c.inflation.stage() + 1) + " of " +
                                       std::to_string(c.spec->stages.size()));
    }
    Vec3 force = -0.5 * air.density_kgpm3 * speed * c.drag_area_m2 * v_rel;
    // Entrained air starts at the air's velocity: m dv/dt = F - (dm_a/dt) v_rel.
    const double ma = c.inflation.started() ? apparentMass(*c.spec, air.density_kgpm3, c.inflation.filledFraction()) : 0.0;
    if (ma != c.apparent_mass_kg) {
      force -= (ma - c.apparent_mass_kg) / m_h * v_rel;
      c.apparent_mass_kg = ma;
      const double mass = c.spec->canopy_mass_kg + ma;
      m_world->setMass(c.body, mass, canopyInertia(*c.spec, mass), c.spec->canopy_mass_kg);
    }
    m_world->applyForce(c.body, force);
    // Spin damping about the canopy's axis (its relative wind): the air resists a spinning canopy,
    // so the twist the risers pass to it is taken out of the system.
    if (c.spec->spin_damping > 0 && speed > 0 && c.inflation.started()) {
      const Vec3 axis = v_rel / speed;
      const double dp = c.spec->nominal_diameter_m * c.spec->inflated_diameter_ratio * std::sqrt(c.inflation.inflation());
      const double coeff = 0.25 * air.density_kgpm3 * speed * c.drag_area_m2 * dp * dp * c.spec->spin_damping;
      m_world->applyTorque(c.body, -coeff * st.omega_world_radps.dot(axis) * axis);
    }
  }
}

void Simulation::updateMetrics() {
  const double t = time();
  for (Canopy& c : m_canopies) {
    if (c.riser < 0 || !m_world->riserActive(c.riser)) continue;
    const RiserState riser = m_world->riser(c.riser);
    const double tension = riser.step_peak_N;
    if (tension > c.peak_tension_N) {
      c.peak_tension_N = tension;
      c.peak_tension_time_s = t;
    }
    trackLoads(c, riser, t);
  }
  // eq. 32 minimum between release and the start of main first-stage inflation (paper IV.A).
  if (m_phase == FlightPhase::kFreeFlight) {
    const double a = m_sample.alpha_total_rad * kRadToDeg;
    if (a < m_result.min_alpha_total_deg) {
      m_result.min_alpha_total_deg = a;
      m_result.min_alpha_total_time_s = t;
    }
  }
}

// The snatch ends at a trough at most this fraction of its peak (trackLoads).
constexpr double kSnatchTroughFraction = 0.5;

// The snatch and the stages' openings, told apart (case_result.h, RiserPeak).
void Simulation::trackLoads(Canopy& c, const RiserState& riser, double t) {
  const auto raise = [t](LoadPeak& p, double tension) {
    if (tension > p.tension_N) {
      p.tension_N = tension;
      p.time_s = t;
    }
  };
  // The snatch begins with the first pull at the riser's full length: a two-point riser pulls only
  // there; a line paying out of its bag, or laid in a bow by the air, pulls a little before, and its
  // snatch begins once its ends are at its length (snatch_timing.h).
  const double rest_m = c.spec->riser.length_m;
  const bool stretched = c.spec->riser.line ? (riser.end_b_m - riser.end_a_m).norm() >= rest_m * snatch::kReachFraction
                                            : riser.length_m >= rest_m * (1.0 - 1e-9);
  if (!c.pulled && !(riser.step_peak_N > 0 && stretched)) {
    // The riser's opening speed, kept until it first pulls: the snatch's c v (massless riser).
    const BodyState cap = m_world->body(m_capsule);
    const Vec3 axis = (riser.end_b_m - riser.end_a_m).normalized();
    c.snatch.speed_mps = axis.dot(m_world->motion(c.body).velocity_mps - cap.pointVelocity(c.attach_body));
  }
  if (!c.pulled && riser.step_peak_N > 0 && stretched) {
    c.pulled = true;
    c.snatching = true;
  }
  if (c.snatching) {
    // Over at the first trough after the peak, down to at most half of it: the pack or bag is up to
    // speed and the tension turns to follow the drag, or the riser went slack. (A line pulled
    // straight out of a bow ripples on the way up as its segments come into line: not a trough.)
    const bool turned = riser.tension_N > c.snatch_last_N && c.snatch_last_N < c.snatch.tension_N &&
                        c.snatch_last_N <= kSnatchTroughFraction * c.snatch.tension_N;
    c.snatch_last_N = riser.tension_N;
    if (!turned && riser.tension_N > 0) {
      raise(c.snatch, riser.step_peak_N);
      return;
    }
    c.snatching = false;
  }
  const int stage = c.inflation.stage();
  if (stage >= 0) raise(c.stage_loads[static_cast<size_t>(stage)], riser.step_peak_N);
}

void Simulation::record() {
  if (!m_options.sink) return;
  const CapsuleSample& s = m_sample;
  const sdr::Telemetry telemetry = m_slots.empty() ? sdr::Telemetry{} : m_slots.front().last_decision.telemetry;
  // The frame that holds at this row's time; a value not computed yet is NaN, an empty cell.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto known = [nan](bool k, double v) { return k ? v : nan; };
  const bool nav = m_nav_known;
  m_row.clear();
  const Vec3 rates = s.rates_body_radps * kRadToDeg;
  m_row.insert(m_row.end(), {s.t_s, s.altitude(), s.position_m.x(), s.position_m.y(), s.velocity_mps.x(),
                             s.velocity_mps.y(), s.velocity_mps.z(), s.airspeed_mps, s.mach, s.qbar_Pa,
                             s.alpha_rad * kRadToDeg, s.beta_rad * kRadToDeg, s.alpha_total_rad * kRadToDeg,
                             rates.x(), rates.y(), rates.z(), s.attitude.w(), s.attitude.x(), s.attitude.y(),
                             s.attitude.z(), s.energy_J, known(nav, m_last_nav.alpha_rad * kRadToDeg),
                             known(nav, m_last_nav.beta_rad * kRadToDeg), known(nav, m_last_nav.qbar_Pa),
                             known(telemetry.rss_pct_known, telemetry.rss_pct),
                             known(telemetry.pitch_pct_known, telemetry.pitch_pct),
                             known(telemetry.prediction_known, telemetry.t_go_s),
                             known(telemetry.prediction_known, telemetry.energy_now_J),
                             known(telemetry.prediction_known, telemetry.energy_min_J)});
  for (const Canopy& c : m_canopies) {
    const bool on = c.riser >= 0 && m_world->riserActive(c.riser);
    m_row.push_back(on ? m_world->riser(c.riser).tension_N : 0.0);
  }
  for (const Canopy& c : m_canopies) m_row.push_back(c.body >= 0 ? c.drag_area_m2 : 0.0);
  m_options.sink->row(m_row, phaseName(m_phase));
}

// The renderer's view of this tick: what the truth model holds, in plain numbers.
void Simulation::recordSnapshot() {
  Snapshot& s = m_snapshot;
  const CapsuleSample& c = m_sample;
  s.t_s = c.t_s;
  s.phase = std::string(phaseName(m_phase));
  s.capsule_position_m = c.position_m;
  s.capsule_attitude = c.attitude;
  s.capsule_cg_body_m = m_model.scene.vehicle.cg();
  s.altitude_m = c.altitude();
  s.airspeed_mps = c.airspeed_mps;
  s.alpha_deg = c.alpha_rad * kRadToDeg;
  s.beta_deg = c.beta_rad * kRadToDeg;
  s.alpha_total_deg = c.alpha_total_rad * kRadToDeg;
  s.rates_dps = c.rates_body_radps * kRadToDeg;
  s.canopies.resize(m_canopies.size());
  s.risers.resize(m_canopies.size());
  for (size_t i = 0; i < m_canopies.size(); ++i) {
    const Canopy& canopy = m_canopies[i];
    const ParachuteSpec& spec = *canopy.spec;
    CanopySnapshot& out = s.canopies[i];
    out.label = canopy.label;
    out.kind = spec.kind == ParachuteKind::kDrogue      ? CanopyKind::kDrogue
               : spec.kind == ParachuteKind::kMainPilot ? CanopyKind::kMainPilot
                                                        : CanopyKind::kMain;
    out.present = canopy.body >= 0;
    out.released = canopy.phase == CanopyPhase::kReleased;
    out.full_diameter_m = spec.nominal_diameter_m * spec.inflated_diameter_ratio;
    out.inflation = canopy.inflation.started() ? canopy.inflation.inflation() : 0.0;
    out.diameter_m = out.full_diameter_m * std::sqrt(out.inflation);  // D_p = D_p,full sqrt(f) (canopy.h)
    out.reefed = canopy.inflation.started() && canopy.inflation.stage() + 1 < static_cast<int>(spec.stages.size());
    if (out.present) {
      const BodyMotion m = m_world->motion(canopy.body);
      out.position_m = m.position_m;
      out.air_velocity_mps = m.velocity_mps - (m_model.wind.at(m.position_m.z()) + m_gust);
    }
    RiserSnapshot& r = s.risers[i];
    r.label = canopy.label;
    r.active = canopy.riser >= 0 && m_world->riserActive(canopy.riser);
    r.rest_length_m = spec.riser.length_m;
    r.line_m.clear();
    r.segment_tension_N.clear();
    r.touching.clear();
    if (r.active) {
      const RiserState st = m_world->riser(canopy.riser);
      r.end_a_m = st.end_a_m;
      r.end_b_m = st.end_b_m;
      r.tension_N = st.tension_N;
      r.taut = st.taut;
      if (m_world->isLine(canopy.riser)) {
        RiserLineState line = m_world->riserLine(canopy.riser);
        r.touching.assign(line.points_m.size(), 0);
        for (const NodeContact& touch : line.contacts) r.touching[static_cast<size_t>(touch.node)] = 1;
        r.line_m = std::move(line.points_m);
        r.segment_tension_N = std::move(line.tension_N);
      }
    } else {
      r.tension_N = 0;
      r.taut = false;
    }
  }
  s.contact_zones = m_contacts.loadedZones();
  m_options.snapshots->snapshot(s);
}

bool Simulation::checkState() {
  // Every body, every step: finite state and nothing absurd (MuJoCo's mj_checkPos idea).
  for (int b = 0; b < m_world->bodyCount(); ++b) {
    const BodyMotion st = m_world->motion(b);
    const char* what = nullptr;
    if (!finite(st.position_m) || !finite(st.velocity_mps) || !finite(st.omega_world_radps)) {
      what = "state is not finite";
    } else if (st.velocity_mps.norm() > 5000.0) {
      what = "speed above 5000 m/s";
    } else if (st.omega_world_radps.norm() > 500.0) {
      what = "angular rate above 500 rad/s";
    } else if (st.position_m.z() < -10000.0) {
      what = "altitude below -10 km";
    }
    if (what) {
      std::string name = "capsule";  // named only on a fault: this loop runs every step
      for (const Canopy& c : m_canopies) {
        if (c.body == b) name = c.label;
      }
      finish(Outcome::kNumericFault, "numeric fault at t = " + formatNumber(time()) + " s: body '" + name + "': " + what);
      return false;
    }
  }
  return true;
}

void Simulation::finish(Outcome outcome, const std::string& diagnostic) {
  m_finished = true;
  m_result.outcome = outcome;
  m_result.diagnostic = diagnostic;
  m_result.steps = m_tick;
  m_result.end_time_s = time();
  countFrames();
  if (m_result.release_time_s >= 0 && !m_result.main_inflation_reached) {
    m_result.free_flight_s = time() - m_result.release_time_s;
  }
  m_result.apex_forward = m_result.release_time_s >= 0 && m_result.min_alpha_total_deg < 90.0;
  m_result.peak_tension.clear();
  for (const Canopy& c : m_canopies) {
    m_result.peak_tension.push_back({c.label, c.peak_tension_N, c.peak_tension_time_s, c.snatch, c.stage_loads});
  }
  m_contacts.writeInto(m_result);
  addEvent("end", "", diagnostic);
}

void Simulation::step() {
  if (m_finished || m_at_branch) return;
  if (m_options.ride && windowOpeningDue()) {
    m_at_branch = true;
    return;
  }
  runSequence();
  // Recorded after this tick's sequence and flight-software frame, so a row's navigation and
  // telemetry are those of the frame that holds at its time.
  if (m_tick % m_model.scene.integration.record_every == 0) record();
  if (m_options.snapshots && m_tick % std::max(m_options.snapshot_every, 1) == 0) recordSnapshot();
  if (m_options.end_at_main_inflation && m_result.main_inflation_reached) {
    finish(Outcome::kCompleted, "");
    return;
  }
  if (m_end_tick >= 0 && m_tick >= m_end_tick) {
    finish(Outcome::kCompleted, "");
    return;
  }
  const SequenceSpec& sequence = m_model.scene.sequence;
  if (time() >= sequence.max_time_s) {
    finish(Outcome::kTimedOut, (sequence.end == RunEnd::kSplashdown ? "not landed by max_time "
                                                                     : "no release and run-out by max_time ") +
                                   formatNumber(sequence.max_time_s) + " s");
    return;
  }
  applyForces();
  // The sample before the step, for the landing's interpolation.
  const Vec3 position_before = m_sample.position_m, velocity_before = m_sample.velocity_mps;
  const double time_before = m_sample.t_s;
  m_world->step(m_h);
  ++m_tick;
  if (m_model.capsule_contact) recordContacts();
  sampleCapsule();
  if (!checkState()) return;
  updateMetrics();
  // Every run ends at the surface: the expected end with end = splashdown, an early one otherwise.
  if (m_sample.altitude() <= sequence.surface_altitude_m) {
    land(position_before, velocity_before, time_before);
    finish(Outcome::kCompleted, sequence.end == RunEnd::kSplashdown ? "" : "reached the surface");
  }
}

// The CG's crossing of the surface, linearly between the samples before and after the step that
// crossed it: a fraction f of the step, the same fraction of the change in position and velocity.
void Simulation::land(const Vec3& position_before_m, const Vec3& velocity_before_mps, double time_before_s) {
  const double surface = m_model.scene.sequence.surface_altitude_m;
  const CapsuleSample& after = m_sample;
  const double drop = position_before_m.z() - after.position_m.z();
  const double f = drop > 0.0 ? std::clamp((position_before_m.z() - surface) / drop, 0.0, 1.0) : 1.0;
  const Vec3 p = position_before_m + f * (after.position_m - position_before_m);
  const Vec3 v = velocity_before_mps + f * (after.velocity_mps - velocity_before_mps);
  m_result.landed = true;
  m_result.landing_time_s = time_before_s + f * (after.t_s - time_before_s);
  m_result.landing_vertical_speed_mps = -v.z();
  m_result.landing_horizontal_speed_mps = std::hypot(v.x(), v.y());
  m_result.landing_x_m = p.x();
  m_result.landing_y_m = p.y();
  m_result.events.push_back(Event{m_result.landing_time_s, "landing", "", surface,
                                  "vertical " + formatNumber(m_result.landing_vertical_speed_mps) + " m/s, horizontal " +
                                      formatNumber(m_result.landing_horizontal_speed_mps) + " m/s"});
}

void Simulation::recordContacts() {
  for (const Canopy& c : m_canopies) {
    if (c.riser < 0 || !m_world->riserActive(c.riser) || !m_world->isLine(c.riser)) continue;
    m_contacts.update(time(), m_h, c.label, m_world->riserContacts(c.riser), m_capsule,
                      c.spec->riser.line->contact_threshold_N);
  }
}

void Simulation::runToBranch() {
  if (!m_options.ride) throw std::logic_error("runToBranch() is for a ride");
  while (!m_finished && !m_at_branch) step();
}

CaseResult Simulation::run() {
  if (m_options.ride) throw std::logic_error("a ride is branched, not run");
  const auto start = std::chrono::steady_clock::now();
  while (!m_finished) step();
  m_result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m_result;
}

int Simulation::bodyCount() const { return m_world->bodyCount(); }

double Simulation::riserTension(const std::string& label) const {
  for (const Canopy& c : m_canopies) {
    if (c.label == label) return c.riser >= 0 && m_world->riserActive(c.riser) ? m_world->riser(c.riser).tension_N : 0.0;
  }
  throw std::invalid_argument("no canopy " + label);
}

double Simulation::canopyDragArea(const std::string& label) const {
  for (const Canopy& c : m_canopies) {
    if (c.label == label) return c.drag_area_m2;
  }
  throw std::invalid_argument("no canopy " + label);
}

Vec3 Simulation::canopyPosition(const std::string& label) const {
  for (const Canopy& c : m_canopies) {
    if (c.label == label) return c.body >= 0 ? m_world->body(c.body).position_m : Vec3::Constant(NAN);
  }
  throw std::invalid_argument("no canopy " + label);
}

}  // namespace chutesim
