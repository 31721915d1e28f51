// Riser contact in the executive (issue 7): the stress scenes with riser lines. The nominal descent
// reports no contact, the apex-forward bag extraction drags the main risers across the forward bay,
// and the CDT-2-like case has the drogue risers wrap the vehicle. Each case's records are
// consistent with its contact intervals.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "scene_fixture.h"
#include "test_budget.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {

// Flies a shipped scene; with `max_time_s`, only that long (the run then ends timed out, its
// records written as at any end).
CaseResult fly(const std::string& scene, double max_time_s = -1) {
  ScenarioSpec spec = test::shippedScene(scene);
  if (max_time_s > 0) spec.sequence.max_time_s = max_time_s;
  const Model model = buildModel(spec);
  RunOptions options;
  options.seed = 1;
  Simulation sim(model, options);
  return sim.run();
}

bool touched(const CaseResult& r, const std::string& riser_prefix, const std::string& zone) {
  return std::any_of(r.contacts.begin(), r.contacts.end(), [&](const ContactRecord& c) {
    return c.loaded && c.riser.rfind(riser_prefix, 0) == 0 && c.zone == zone;
  });
}

// The per-zone records and the per-node intervals tell the same story: every interval's riser and
// zone has a record, damage adds up, and no interval's peak exceeds its record's (a record's peak
// is of all the riser's nodes on the zone at once).
void checkConsistent(const CaseResult& r) {
  for (const ContactRecord& c : r.contacts) {
    double damage = 0, peak = 0;
    for (const ContactInterval& iv : r.contact_intervals) {
      if (iv.riser != c.riser || iv.zone != c.zone) continue;
      damage += iv.damage_J;
      peak = std::max(peak, iv.peak_normal_N);
      CHECK(iv.end_s >= iv.start_s);
    }
    CAPTURE(c.riser);
    CAPTURE(c.zone);
    CHECK(damage == doctest::Approx(c.damage_J).epsilon(1e-9));
    CHECK(peak <= c.peak_normal_N * (1 + 1e-12));
    CHECK(c.contact_time_s > 0);
    CHECK(c.damage_J >= 0);
  }
}

}  // namespace

TEST_CASE("riser contact: the nominal stress scene reports no riser contact") {
  if (!test::kFullStudy) return;  // a whole descent: the Release suite's (test_budget.h)
  const CaseResult r = fly("stress/nominal.xml");
  CHECK(r.outcome == Outcome::kCompleted);
  CHECK(r.main_inflation_reached);
  CHECK_FALSE(r.riserContact());
  CHECK(r.contactZones().empty());
  // Touches lighter than the threshold (a slack main riser lying on the bay as it pays out) stay
  // in the records: under 1 kN, with next to no rubbing.
  CHECK(r.peakContactForce() < 1000.0);
  CHECK(r.riserDamage() < 1.0);
  checkConsistent(r);
}

TEST_CASE("riser contact: an apex-forward bag extraction drags the main risers across the forward bay") {
  if (!test::kFullStudy) return;  // a whole descent: the Release suite's (test_budget.h)
  const CaseResult r = fly("stress/apex_forward_bag_extraction.xml");
  CHECK(r.outcome == Outcome::kCompleted);
  CHECK(r.riserContact());
  CHECK(touched(r, "main_", "forward_bay_cover"));
  CHECK(r.peakContactForce() > 10e3);  // a loaded riser on the bay's edge, not a light touch
  CHECK(r.riserDamage() > 100.0);
  checkConsistent(r);
}

TEST_CASE("riser contact: apex forward at drogue line stretch, the drogue risers wrap the vehicle (CDT-2-like)") {
  const CaseResult r = fly("stress/cdt2_like.xml", 6.0);
  CHECK(r.riserContact());
  CHECK(touched(r, "drogue_", "heat_shield"));
  CHECK(touched(r, "drogue_", "backshell"));
  checkConsistent(r);
}
