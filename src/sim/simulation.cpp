// The executive of one case: construction, the step as a fixed list of stages, the time base and
// the test accessors. Each stage lives in a file of its own (docs/architecture.md lists them in
// order with their files).
#include "sim/simulation.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "aero/dryden_turbulence.h"
#include "core/splitmix64.h"
#include "physics/physics_world.h"
#include "sim/flight_software.h"
#include "sim/timeseries_columns.h"
#include "sim/world_builder.h"

namespace chutesim {
namespace {

// A stream seed per component, derived from the case seed (DESIGN.md convention 7): the
// splitmix64 finaliser of seed ^ a fixed tag.
std::uint64_t componentSeed(std::uint64_t seed, std::uint64_t tag) {
  return splitMix64Finalise(seed ^ (tag * kSplitMix64Gamma));
}
constexpr std::uint64_t kTurbulenceTag = 1;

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
      if (!addFlightSoftware(name)) throw std::invalid_argument("no flight-software strategy '" + name + "' to ride");
    }
  } else if (options.release_offset_s >= 0) {
    m_result.strategy = "scheduled";
  } else {
    m_result.strategy = scene.release.strategy;
    addFlightSoftware(scene.release.strategy);  // none for the oracle, which is flown by a release time
  }
  m_sdr_ticks = std::max<long long>(1, ticksFor(1.0 / scene.release.rate_hz));

  m_capsule = addCapsule(*m_world, model);
  if (model.capsule_contact) m_contacts = ContactRecorder(model.capsule_contact->zoneNames());
  m_canopies = stowedCanopies(scene);
  sampleCapsule();
  if (!m_options.impose) m_options.impose = scene.impose;
  if (m_options.impose && !isImposableEvent(m_options.impose->event)) {
    throw std::invalid_argument("no event '" + m_options.impose->event + "' to impose a state at");
  }
  imposeAt("start");
  if (m_options.sink) m_options.sink->columns(timeseriesHeader(m_canopies));
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation::Simulation(const Simulation&) = default;

bool Simulation::addFlightSoftware(const std::string& name) {
  FlightSoftwareSlot slot;
  slot.name = name;
  slot.strategy = DeepPtr(makeStrategy(m_model, name));
  if (!slot.strategy) return false;
  m_slots.push_back(std::move(slot));
  return true;
}

// Time is the integer tick over the whole number of ticks per second when the step is 1/N s
// (the usual case), so that 0.002 s steps give t = 62.806 exactly as printed, not 62.806000000000004.
double Simulation::time() const {
  if (m_ticks_per_second > 0) return static_cast<double>(m_tick) / static_cast<double>(m_ticks_per_second);
  return static_cast<double>(m_tick) * m_h;
}

long long Simulation::ticksFor(double seconds) const { return std::llround(seconds / m_h); }

void Simulation::addEvent(const std::string& name, const std::string& subject, const std::string& detail) {
  m_result.events.push_back(Event{time(), name, subject, m_sample.altitude(), detail});
}

// One tick (mj_step's shape): each call is a stage, in this fixed order.
void Simulation::step() {
  if (m_finished || m_at_branch) return;
  if (m_options.ride && windowOpeningDue()) {  // shared_ride.cpp: the branch point
    m_at_branch = true;
    return;
  }
  StageClock clock(m_options.profile);             // the benchmark's breakdown (step_profile.h)
  runSequence();                                   // deployment_sequence.cpp
  clock.lap(StepStage::kSequence);
  runFlightSoftware();                             // flight_software_rate_group.cpp
  clock.lap(StepStage::kFlightSoftware);
  if (m_tick == m_release_tick) releaseDrogues();  // deployment_sequence.cpp
  clock.lap(StepStage::kSequence);
  recordTick();                                    // recording.cpp, snapshot_fill.cpp
  clock.lap(StepStage::kRecording);
  if (endBeforeStep()) return;                     // run_end.cpp
  clock.lap(StepStage::kChecks);
  applyForces();                                   // air_loads.cpp
  clock.lap(StepStage::kAirLoads);
  const CapsuleSample before = m_sample;           // for the landing's interpolation
  m_world->step(m_h);                              // physics/physics_world.cpp
  ++m_tick;
  clock.lap(StepStage::kPhysics);
  recordContacts();                                // contact_recording.cpp
  clock.lap(StepStage::kContacts);
  sampleCapsule();                                 // capsule_sampling.cpp
  clock.lap(StepStage::kSampling);
  if (!checkState()) return;                       // run_end.cpp, fault_check.cpp
  clock.lap(StepStage::kChecks);
  updateMetrics();                                 // load_tracking.cpp
  endAtSurface(before);                            // run_end.cpp
  clock.lap(StepStage::kMetrics);
  if (m_options.profile) ++m_options.profile->steps;
}

CaseResult Simulation::run() {
  if (m_options.ride) throw std::logic_error("a ride is branched, not run");
  const auto start = std::chrono::steady_clock::now();
  while (!m_finished) step();
  m_result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m_result;
}

int Simulation::bodyCount() const { return m_world->bodyCount(); }
LineWork Simulation::lineWork() const { return m_world->lineWork(); }

const Canopy& Simulation::canopy(const std::string& label) const {
  for (const Canopy& c : m_canopies) {
    if (c.label == label) return c;
  }
  throw std::invalid_argument("no canopy " + label);
}

double Simulation::riserTension(const std::string& label) const {
  const Canopy& c = canopy(label);
  return c.riser >= 0 && m_world->riserActive(c.riser) ? m_world->riser(c.riser).tension_N : 0.0;
}

double Simulation::canopyDragArea(const std::string& label) const { return canopy(label).drag_area_m2; }

Vec3 Simulation::canopyPosition(const std::string& label) const {
  const Canopy& c = canopy(label);
  return c.body >= 0 ? m_world->body(c.body).position_m : Vec3::Constant(NAN);
}

}  // namespace chutesim
