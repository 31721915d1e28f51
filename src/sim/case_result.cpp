#include "sim/case_result.h"

#include <algorithm>

namespace chutesim {

bool CaseResult::riserContact() const {
  return std::any_of(contacts.begin(), contacts.end(), [](const ContactRecord& r) { return r.loaded; });
}

std::vector<std::string> loadedZones(const std::vector<ContactRecord>& records) {
  std::vector<std::string> zones;
  for (const ContactRecord& r : records) {
    if (r.loaded && std::find(zones.begin(), zones.end(), r.zone) == zones.end()) zones.push_back(r.zone);
  }
  return zones;
}

std::vector<std::string> CaseResult::contactZones() const { return loadedZones(contacts); }

double CaseResult::peakContactForce() const {
  double peak = 0;
  for (const ContactRecord& r : contacts) peak = std::max(peak, r.peak_normal_N);
  return peak;
}

double CaseResult::riserDamage() const {
  double sum = 0;
  for (const ContactRecord& r : contacts) sum += r.damage_J;
  return sum;
}

}  // namespace chutesim
