// The renderer's snapshots: recorded by the executive with what the truth model holds, and read
// back from snapshots.csv bit for bit, so a recorded run renders the same later.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/input_error.h"
#include "scene_fixture.h"
#include "sim/simulation.h"
#include "sim/snapshot_file.h"
#include "check_near.h"

using namespace chutesim;

namespace {

struct Tee : SnapshotSink {
  SnapshotSink* a;
  SnapshotSink* b;
  Tee(SnapshotSink* x, SnapshotSink* y) : a(x), b(y) {}
  void snapshot(const Snapshot& s) override {
    a->snapshot(s);
    b->snapshot(s);
  }
};

void checkSame(const Snapshot& x, const Snapshot& y) {
  CHECK(x.t_s == y.t_s);
  CHECK(x.phase == y.phase);
  CHECK(x.capsule_position_m == y.capsule_position_m);
  CHECK(x.capsule_attitude.coeffs() == y.capsule_attitude.coeffs());
  CHECK(x.capsule_cg_body_m == y.capsule_cg_body_m);
  CHECK(x.alpha_total_deg == y.alpha_total_deg);
  CHECK(x.rates_dps == y.rates_dps);
  REQUIRE(x.canopies.size() == y.canopies.size());
  for (size_t i = 0; i < x.canopies.size(); ++i) {
    const auto& a = x.canopies[i];
    const auto& b = y.canopies[i];
    CHECK(a.label == b.label);
    CHECK(a.kind == b.kind);
    CHECK(a.present == b.present);
    CHECK(a.released == b.released);
    CHECK(a.position_m == b.position_m);
    CHECK(a.air_velocity_mps == b.air_velocity_mps);
    CHECK(a.inflation == b.inflation);
    CHECK(a.diameter_m == b.diameter_m);
    CHECK(a.reefed == b.reefed);
    const auto& r = x.risers[i];
    const auto& q = y.risers[i];
    CHECK(r.active == q.active);
    CHECK(r.end_a_m == q.end_a_m);
    CHECK(r.end_b_m == q.end_b_m);
    CHECK(r.tension_N == q.tension_N);
    CHECK(r.taut == q.taut);
    CHECK(r.line_m == q.line_m);
    CHECK(r.segment_tension_N == q.segment_tension_N);
    CHECK(r.touching == q.touching);
    CHECK(r.leg_anchors_m == q.leg_anchors_m);
  }
  CHECK(x.contact_zones == y.contact_zones);
}

// Flies `model` with its snapshots both kept in memory and written to a file, every `every` steps;
// the header line of the file, what was kept, and what the file gives back.
struct Recorded {
  std::string header;
  SnapshotRecorder memory;
  std::vector<Snapshot> read;
};
void record(const Model& model, int every, const std::string& name, Recorded& out) {
  const std::string path = (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()) + ".csv")).string();
  {
    SnapshotFileWriter file(path);
    Tee tee(&out.memory, &file);
    RunOptions options;
    options.snapshots = &tee;
    options.snapshot_every = every;
    Simulation(model, options).run();
    file.close();
  }
  std::ifstream in(path);
  std::getline(in, out.header);
  std::getline(in, out.header);
  in.close();
  out.read = readSnapshots(path);
  std::filesystem::remove(path);
}

}  // namespace

TEST_CASE("snapshots: what the executive records is the truth, and snapshots.csv gives it back exactly") {
  const Model model = buildModel(test::shippedScene("nominal.xml"));
  Recorded recorded;
  record(model, 40, "snapshots", recorded);  // 10 Hz keeps the test short
  const SnapshotRecorder& memory = recorded.memory;
  const std::vector<Snapshot>& read = recorded.read;
  CHECK(recorded.header.find("bridle_legs") == std::string::npos);  // no bridles: the file as before
  REQUIRE(read.size() == memory.all().size());
  REQUIRE(read.size() > 700);  // about 80 s at 10 Hz
  for (size_t k = 0; k < read.size(); k += 37) checkSame(memory.all()[k], read[k]);
  checkSame(memory.all().back(), read.back());

  // The truth in them: two drogues and three pilots and mains; the drogues taut and inflated under
  // the ride, released after; tension in the riser of an inflated canopy; the CG and attitude as sampled.
  const Snapshot* ride = nullptr;
  const Snapshot* end = &read.back();
  for (const auto& s : read) {
    if (s.phase == "drogue_ride" && s.t_s > 30) {
      ride = &s;
      break;
    }
  }
  REQUIRE(ride != nullptr);
  REQUIRE(ride->canopies.size() == 8);
  CHECK(ride->canopies[0].kind == CanopyKind::kDrogue);
  CHECK(ride->canopies[0].present);
  CHECK(ride->canopies[0].inflation == doctest::Approx(1.0));
  CHECK(ride->risers[0].active);
  CHECK(ride->risers[0].taut);
  CHECK(ride->risers[0].tension_N > 1000);
  CHECK_NEAR_VEC(ride->risers[0].end_b_m, ride->canopies[0].position_m, 1e-9);  // the riser ends at the canopy
  CHECK_FALSE(ride->canopies[7].present);  // the mains are still stowed
  CHECK(end->canopies[0].released);
  CHECK_FALSE(end->risers[0].active);
  CHECK(end->canopies[7].present);
  CHECK(end->capsule_cg_body_m == model.scene.vehicle.cg());
}

TEST_CASE("snapshots: riser lines, their touching segments and the zones hit come back exactly") {
  // The CDT-2-like stress scene's first 5 s: the drogue risers, lines, wrap the tumbling capsule.
  ScenarioSpec scene = test::shippedScene("stress/cdt2_like.xml");
  scene.sequence.max_time_s = 5.0;
  const Model model = buildModel(scene);
  Recorded recorded;
  record(model, 20, "snapshots_lines", recorded);
  const SnapshotRecorder& memory = recorded.memory;
  const std::vector<Snapshot>& read = recorded.read;
  REQUIRE(read.size() == memory.all().size());
  bool lines = false, touching = false;
  for (size_t k = 0; k < read.size(); ++k) {
    checkSame(memory.all()[k], read[k]);
    for (const RiserSnapshot& r : read[k].risers) {
      lines = lines || !r.line_m.empty();
      for (unsigned char t : r.touching) touching = touching || t;
      if (!r.line_m.empty()) CHECK(r.segment_tension_N.size() + 1 == r.line_m.size());
    }
  }
  CHECK(lines);
  CHECK(touching);
  CHECK_FALSE(read.back().contact_zones.empty());
}

TEST_CASE("snapshots: a bridle's leg anchors come back exactly, on the capsule where it is") {
  // The nominal scene's first drogue on a two-leg bridle (issue 18); the file has its bridle_legs
  // column, and the scene without bridles has none (its files are as before).
  ScenarioSpec scene = test::quiet(test::shippedScene("nominal.xml"));
  scene.sequence.max_time_s = 8.0;
  for (ParachuteSpec& p : scene.parachutes) {
    if (p.kind != ParachuteKind::kDrogue) continue;
    const Vec3 a = p.attach_m[0];
    p.canopy_legs = {{BridleLegSpec{a + Vec3(-0.3, 0.3, 0), 0.6, {}}, BridleLegSpec{a + Vec3(-0.3, -0.3, 0), 0.6, {}}}, {}};
  }
  const Model model = buildModel(scene);
  Recorded recorded;
  record(model, 20, "snapshots_legs", recorded);
  const SnapshotRecorder& memory = recorded.memory;
  const std::vector<Snapshot>& read = recorded.read;
  CHECK(recorded.header.find(",bridle_legs,contact_zones") != std::string::npos);
  REQUIRE(read.size() == memory.all().size());
  for (size_t k = 0; k < read.size(); ++k) checkSame(memory.all()[k], read[k]);
  const Snapshot& last = read.back();
  REQUIRE(last.risers[0].leg_anchors_m.size() == 2);
  CHECK(last.risers[1].leg_anchors_m.empty());
  // The anchors are the capsule's points, and the taut drogue's confluence within each leg's reach.
  const Vec3 anchor = last.capsule_position_m + last.capsule_attitude * (model.scene.parachutes[0].canopy_legs[0][0].anchor_m - last.capsule_cg_body_m);
  CHECK_NEAR_VEC(last.risers[0].leg_anchors_m[0], anchor, 1e-9);
  REQUIRE(last.risers[0].active);
  for (const Vec3& a : last.risers[0].leg_anchors_m) CHECK((last.risers[0].end_a_m - a).norm() <= 0.6 * (1 + 1e-6));
}

TEST_CASE("snapshots: a file that is not one, or a damaged row, is an input error naming file and line") {
  const std::string path = (std::filesystem::temp_directory_path() / ("bad_snapshots_" + std::to_string(getpid()) + ".csv")).string();
  {
    std::ofstream(path) << "t_s,phase\n1,x\n";
  }
  CHECK_THROWS_AS(readSnapshots(path), InputError);
  {
    SnapshotFileWriter w(path);
    Snapshot s;
    s.phase = "window";
    w.snapshot(s);
  }
  {
    std::ofstream(path, std::ios::app) << "1,window,nan,0,0,1,0,0,0,0,0,0,0,0,0,0,180,0,0,0,\n";  // the last: contact_zones
  }
  try {
    readSnapshots(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.where().line == 4);
    CHECK(std::string(e.what()).find("x_m") != std::string::npos);
  }
  std::filesystem::remove(path);
  CHECK_THROWS_AS(readSnapshots(path), InputError);  // missing
}
