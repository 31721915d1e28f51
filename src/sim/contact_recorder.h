#pragma once
// Riser contact records (issue 7): after every step, the nodes of each riser line that touch the
// capsule, gathered per riser and zone (ContactRecord) and per node and zone from first touch to
// last (ContactInterval). Part of a case's state: a branch copies it.
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "physics/body_types.h"
#include "sim/case_result.h"

namespace chutesim {

class ContactRecorder {
 public:
  explicit ContactRecorder(std::vector<std::string> zone_names = {}) : m_zones(std::move(zone_names)) {}

  // A line's touching nodes after a step of h ending at t (only contacts on `body`, the capsule,
  // count). A record is `loaded` once the riser presses on the zone with threshold_N or more.
  void update(double t_s, double h_s, const std::string& riser, const std::vector<NodeContact>& contacts, int body,
              double threshold_N);
  // Closes every open interval (end of the run, or the riser is gone).
  void closeAll();
  void closeRiser(const std::string& riser);
  // Into the case record: per riser and zone in the order first touched, and the closed intervals.
  void writeInto(CaseResult& result) const;
  // The zones pressed on at or above a riser's threshold so far, in the order first loaded.
  std::vector<std::string> loadedZones() const;

 private:
  const std::string& zoneName(int zone) const;
  std::vector<std::string> m_zones;
  std::vector<ContactRecord> m_records;
  std::map<std::pair<std::string, int>, size_t> m_record_of;  // (riser, zone) -> index
  // Open intervals by (riser, node, zone), and whether each was touched on the last update.
  std::map<std::tuple<std::string, int, int>, ContactInterval> m_open;
  std::vector<ContactInterval> m_closed;
};

}  // namespace chutesim
