#pragma once
// The executive of one case (DESIGN.md convention 5): integer ticks, a fixed stage order each tick
//   sample truth -> sequence and release logic -> forces -> physics step -> metrics, record, checks
// and a case record at the end.
#include <cstdint>
#include <memory>
#include <vector>

#include "nav/navigation.h"
#include "sdr/decision.h"
#include "sdr/strategy.h"
#include "sim/capsule_sample.h"
#include "sim/case_result.h"
#include "sim/flight_phase.h"
#include "sim/model.h"
#include "sim/timeseries_sink.h"

namespace chutesim {

class PhysicsWorld;
struct Canopy;
class DrydenTurbulence;

struct RunOptions {
  std::uint64_t seed = 1;
  TimeseriesSink* sink = nullptr;  // optional
  // Analysis (the oracle): command the release this long after the window opens, at physics-tick
  // resolution, instead of asking the flight software. Negative: fly the scene's strategy.
  double release_offset_s = -1.0;
};

class Simulation {
 public:
  Simulation(const Model& model, const RunOptions& options);
  ~Simulation();

  // Runs to the end (release + run_after_release), a numerical fault or max_time.
  CaseResult run();

  // Stepping interface for tests and tools.
  void step();
  bool finished() const { return m_finished; }
  double time() const;
  long long tick() const { return m_tick; }
  const CapsuleSample& sample() const { return m_sample; }
  FlightPhase phase() const { return m_phase; }
  const CaseResult& result() const { return m_result; }
  // Tension, length and taut flag of every riser ever created (by canopy label), for tests.
  int bodyCount() const;  // bodies in the physics world now
  double riserTension(const std::string& label) const;
  double canopyDragArea(const std::string& label) const;
  Vec3 canopyPosition(const std::string& label) const;

 private:
  void buildCanopies();
  void sampleCapsule();
  void runSequence();
  void runFlightSoftware();
  void fireMortar(Canopy& canopy);
  void extractBag(Canopy& main);
  void commandRelease(sdr::ReleaseReason reason);
  void releaseDrogues();
  void applyForces();
  void updateMetrics();
  void record();
  bool checkState();
  void addEvent(const std::string& name, const std::string& subject, const std::string& detail = "");
  void finish(Outcome outcome, const std::string& diagnostic);

  const Model& m_model;
  RunOptions m_options;
  std::unique_ptr<PhysicsWorld> m_world;
  std::unique_ptr<DrydenTurbulence> m_turbulence;
  std::unique_ptr<sdr::Strategy> m_strategy;  // nullptr when the release time is imposed (oracle)
  Navigation m_navigation;
  long long m_sdr_ticks = 10;       // flight-software period in ticks
  bool m_sdr_running = false;       // from the first drogue line stretch
  sdr::Decision m_last_decision;    // held between frames for the recorder
  sdr::NavState m_last_nav;
  std::vector<Canopy> m_canopies;
  int m_capsule = -1;
  double m_h = 0.002;
  long long m_ticks_per_second = 0;  // 1/h when that is whole, else 0
  long long m_tick = 0;
  long long m_end_tick = -1;        // set once the release has happened
  long long m_release_tick = -1;    // physical release tick, from the command and the latency
  long long m_window_close_tick = -1;
  long long m_window_open_tick = -1;
  double m_drogue_mortar_time_s = -1;
  bool m_finished = false;
  FlightPhase m_phase = FlightPhase::kPreDeploy;
  CapsuleSample m_sample;
  Vec3 m_gust = Vec3::Zero();
  CaseResult m_result;
  std::vector<double> m_row;  // reused recording buffer
};

}  // namespace chutesim
