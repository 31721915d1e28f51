#pragma once
// The executive of one case (DESIGN.md convention 5): integer ticks, a fixed stage order each tick
//   sequence -> flight software -> release -> record -> end? -> forces -> physics step -> contacts
//   -> sample truth -> fault check -> metrics -> surface?
// and a case record at the end. step() is that list; each stage is in a file of its own
// (docs/architecture.md).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/deep_ptr.h"

#include "nav/navigation.h"
#include "physics/body_types.h"
#include "chutesim/sdr/decision.h"
#include "chutesim/sdr/strategy.h"
#include "sim/capsule_sample.h"
#include "sim/case_result.h"
#include "sim/contact_recorder.h"
#include "sim/flight_phase.h"
#include "sim/model.h"
#include "sim/snapshot_sink.h"
#include "sim/step_profile.h"
#include "sim/timeseries_sink.h"

namespace chutesim {

class PhysicsWorld;
struct Canopy;
struct RiserState;
class DrydenTurbulence;

struct RunOptions {
  std::uint64_t seed = 1;
  TimeseriesSink* sink = nullptr;  // optional
  SnapshotSink* snapshots = nullptr;  // optional: the renderer's input, every snapshot_every ticks
  int snapshot_every = 4;
  // Analysis (the oracle): command the release this long after the window opens, at physics-tick
  // resolution, instead of asking the flight software. Negative: fly the scene's strategy.
  double release_offset_s = -1.0;
  // The shared ride (mc): fly the ride under the drogues once for several strategies, every one of
  // them stepped on the same navigated frames, and stop at the branch point: the start of the first
  // flight-software tick at which the window's opening rule holds. Before it no decision can act
  // (a release is honoured only in the window), so branch() continues each strategy, or an imposed
  // release, exactly as its straight run would. The scene's own strategy is not flown; no sink.
  bool ride = false;
  std::vector<std::string> ride_strategies;
  // Analysis (oracle trials): end the run at main first-stage inflation, where the minimum total
  // angle of attack of eq. 32 is final; what comes after is not flown.
  bool end_at_main_inflation = false;
  // Analysis (stress sweeps, issue 7): at the first `event`, set the capsule's air angles and body
  // rates to these values (NaN keeps the present one), turning it by the least rotation that gives
  // the angles and keeping its position and velocity. Events: "start", "drogue_mortar" (the first
  // drogue's, before it fires), "drogue_line_stretch",
  // "release" (physical), "bag_extraction" (the first main bag), "main_line_stretch" (the first).
  // Unset: the scene's <impose>, if any.
  std::optional<ImposeSpec> impose;
  // The benchmark (issue 19): the time of each stage of the step is added here.
  StepProfile* profile = nullptr;
};

// The events ImposedState knows.
bool isImposableEvent(const std::string& event);

class Simulation {
 public:
  Simulation(const Model& model, const RunOptions& options);
  Simulation(Simulation&&) noexcept;
  ~Simulation();

  // Runs to the end (release + run_after_release, or the surface with end = splashdown), the
  // surface, a numerical fault or max_time. Not for a ride.
  CaseResult run();

  // The shared ride: steps to the branch point, or to the end when the case ends before it.
  void runToBranch();
  bool atBranch() const { return m_at_branch; }
  // A copy of the ride at its branch point (or end) that flies on bit-identically to the straight
  // run of one of the ride's strategies, or of a release imposed `release_offset_s` after window open.
  Simulation branch(const std::string& strategy) const;
  // `end_at_main_inflation` as in RunOptions.
  Simulation branchScheduled(double release_offset_s, bool end_at_main_inflation = false) const;

  // Stepping interface for tests and tools.
  void step();
  bool finished() const { return m_finished; }
  double time() const;
  long long tick() const { return m_tick; }
  const CapsuleSample& sample() const { return m_sample; }
  FlightPhase phase() const { return m_phase; }
  const CaseResult& result() const { return m_result; }
  // For tests: the bodies in the physics world now, and a canopy's riser tension (0 when its riser
  // is gone), drag area and position (NaN before it leaves the capsule), by label ("drogue_1").
  int bodyCount() const;
  // What the riser lines have cost so far (the benchmark's per-node figures).
  LineWork lineWork() const;
  double riserTension(const std::string& label) const;
  double canopyDragArea(const std::string& label) const;
  Vec3 canopyPosition(const std::string& label) const;

 private:
  // One strategy of the flight software and what the executive keeps of it. In a ride each one
  // keeps its own counts, and its first invalid-input event is held back with its place in the log
  // until a branch adopts it.
  struct FlightSoftwareSlot {
    std::string name;
    DeepPtr<sdr::Strategy> strategy;
    sdr::Decision last_decision;  // held between frames for the recorder
    long long frames = 0;
    long long invalid_frames = 0;
    long long held_event_index = -1;
    Event held_event;
  };

  Simulation(const Simulation&);  // for branches only
  bool addFlightSoftware(const std::string& name);  // false: no strategy of that name flies (the oracle)
  long long ticksFor(double seconds) const;
  void addEvent(const std::string& name, const std::string& subject, const std::string& detail = "");
  const Canopy& canopy(const std::string& label) const;

  // The stages of step(), in order, each in its own file (docs/architecture.md).
  // capsule_sampling.cpp
  void sampleCapsule();
  // deployment_sequence.cpp
  void runSequence();
  void fireMortar(Canopy& canopy);
  void rigRiser(Canopy& canopy, int from_body, const Vec3& r_body_m);
  void extractBag(Canopy& main);
  void stretchLines(Canopy& canopy, double t_s);
  void commandRelease(sdr::ReleaseReason reason);
  void releaseDrogues();
  // state_imposer.cpp
  void imposeAt(const std::string& event);
  void imposeState();
  // flight_software_rate_group.cpp
  bool windowOpeningDue() const;
  void runFlightSoftware();
  void countConditions(const sdr::Telemetry& telemetry, double since_open_s);
  sdr::NavState navigatedState() const;
  // recording.cpp, snapshot_fill.cpp
  void recordTick();
  void record();
  void recordSnapshot();
  // contact_recording.cpp
  void recordContacts();
  // air_loads.cpp
  void applyForces();
  void applyCapsuleAero();
  void applyCanopyAero(Canopy& canopy, double t_s);
  // load_tracking.cpp
  void updateMetrics();
  void trackLoads(Canopy& canopy, const RiserState& riser, double t_s);
  void breakRiser(Canopy& canopy, double tension_N);
  // run_end.cpp
  bool endBeforeStep();
  bool checkState();
  void endAtSurface(const CapsuleSample& before);
  void land(const CapsuleSample& before);
  void finish(Outcome outcome, const std::string& diagnostic);
  // shared_ride.cpp
  void requireBranchPoint() const;
  void adoptFlightSoftware();
  void countFrames();

  const Model& m_model;
  RunOptions m_options;
  DeepPtr<PhysicsWorld> m_world;
  DeepPtr<DrydenTurbulence> m_turbulence;
  std::vector<FlightSoftwareSlot> m_slots;  // one strategy; none when the release is imposed; a ride's several
  bool m_at_branch = false;
  Navigation m_navigation;
  long long m_sdr_ticks = 10;       // flight-software period in ticks
  bool m_sdr_running = false;       // from the first drogue line stretch
  sdr::NavState m_last_nav;
  bool m_nav_known = false;         // m_last_nav holds a frame's navigated state
  std::vector<Canopy> m_canopies;
  int m_capsule = -1;
  double m_h = 0.002;
  long long m_ticks_per_second = 0;  // 1/h when that is whole, else 0
  long long m_tick = 0;
  long long m_end_tick = -1;        // set once the release has happened (end = release; splashdown: never)
  long long m_release_tick = -1;    // physical release tick, from the command and the latency
  long long m_window_close_tick = -1;
  long long m_window_open_tick = -1;
  double m_drogue_mortar_time_s = -1;
  bool m_finished = false;
  FlightPhase m_phase = FlightPhase::kPreDeploy;
  CapsuleSample m_sample;
  Vec3 m_gust = Vec3::Zero();
  CaseResult m_result;
  ContactRecorder m_contacts;  // riser lines' touches on the capsule
  bool m_imposed = false;
  std::vector<double> m_row;  // reused recording buffer
  Snapshot m_snapshot;  // reused snapshot buffer
};

}  // namespace chutesim
