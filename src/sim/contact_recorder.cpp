#include "sim/contact_recorder.h"

#include <algorithm>

namespace chutesim {

const std::string& ContactRecorder::zoneName(int zone) const {
  static const std::string unknown = "unknown";
  return zone >= 0 && zone < static_cast<int>(m_zones.size()) ? m_zones[static_cast<size_t>(zone)] : unknown;
}

void ContactRecorder::update(double t, double h, const std::string& riser, const std::vector<NodeContact>& contacts,
                             int body, double threshold_N) {
  // Per zone this step: the normal force of all the riser's nodes on it, and the sums that give the
  // normal-force-weighted sliding speed and the rubbing power.
  struct ZoneStep {
    double normal = 0, weighted_slip = 0, power = 0;
  };
  std::map<int, ZoneStep> zones;
  std::vector<std::tuple<std::string, int, int>> touched;
  for (const NodeContact& c : contacts) {
    if (c.body != body) continue;
    ZoneStep& z = zones[c.zone];
    z.normal += c.normal_N;
    z.weighted_slip += c.normal_N * c.slip_mps;
    z.power += c.friction_N * c.slip_mps;
    const auto key = std::make_tuple(riser, c.node, c.zone);
    auto [it, fresh] = m_open.try_emplace(key);
    ContactInterval& iv = it->second;
    if (fresh) {
      iv.riser = riser;
      iv.node = c.node;
      iv.zone = zoneName(c.zone);
      iv.start_s = t - h;
      iv.point_m = c.point_shape_m;
    }
    iv.end_s = t;
    if (c.normal_N > iv.peak_normal_N) {
      iv.peak_normal_N = c.normal_N;
      iv.point_m = c.point_shape_m;
    }
    iv.slide_m += h * c.slip_mps;
    iv.damage_J += h * c.friction_N * c.slip_mps;
    touched.push_back(key);
  }
  // This riser's intervals not touched on this step are over.
  for (auto it = m_open.begin(); it != m_open.end();) {
    if (std::get<0>(it->first) == riser && std::find(touched.begin(), touched.end(), it->first) == touched.end()) {
      m_closed.push_back(it->second);
      it = m_open.erase(it);
    } else {
      ++it;
    }
  }
  for (const auto& [zone, z] : zones) {
    const auto key = std::make_pair(riser, zone);
    auto found = m_record_of.find(key);
    if (found == m_record_of.end()) {
      ContactRecord r;
      r.riser = riser;
      r.zone = zoneName(zone);
      r.first_contact_s = t - h;
      found = m_record_of.emplace(key, m_records.size()).first;
      m_records.push_back(r);
    }
    ContactRecord& r = m_records[found->second];
    r.contact_time_s += h;
    if (z.normal > r.peak_normal_N) {
      r.peak_normal_N = z.normal;
      r.peak_time_s = t;
    }
    r.loaded = r.loaded || r.peak_normal_N >= threshold_N;
    if (z.normal > 0) r.slide_m += h * z.weighted_slip / z.normal;
    r.damage_J += h * z.power;
  }
}

void ContactRecorder::closeRiser(const std::string& riser) {
  for (auto it = m_open.begin(); it != m_open.end();) {
    if (std::get<0>(it->first) == riser) {
      m_closed.push_back(it->second);
      it = m_open.erase(it);
    } else {
      ++it;
    }
  }
}

void ContactRecorder::closeAll() {
  for (auto& [key, iv] : m_open) m_closed.push_back(iv);
  m_open.clear();
}

std::vector<std::string> ContactRecorder::loadedZones() const { return chutesim::loadedZones(m_records); }

void ContactRecorder::writeInto(CaseResult& result) const {
  result.contacts = m_records;
  result.contact_intervals = m_closed;
  for (const auto& [key, iv] : m_open) result.contact_intervals.push_back(iv);
  std::stable_sort(result.contact_intervals.begin(), result.contact_intervals.end(),
                   [](const ContactInterval& a, const ContactInterval& b) { return a.start_s < b.start_s; });
}

}  // namespace chutesim
