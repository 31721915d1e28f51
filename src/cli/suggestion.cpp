#include "cli/suggestion.h"

#include <algorithm>

namespace chutesim::cli {
namespace {

// Optimal string alignment distance (Levenshtein with adjacent transpositions).
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1, 0));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string nearestName(const std::string& given, const std::vector<std::string>& known) {
  if (given.empty()) return "";
  std::string best;
  std::size_t best_distance = 0;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(given, k);
    const std::size_t allowed = std::max<std::size_t>(1, std::max(given.size(), k.size()) / 3);
    if (d <= allowed && (best.empty() || d < best_distance)) {
      best = k;
      best_distance = d;
    }
  }
  if (!best.empty()) return best;
  std::string prefixed;
  for (const std::string& k : known) {
    if (k.rfind(given, 0) != 0) continue;
    if (!prefixed.empty()) return "";  // the start of several: no one guess
    prefixed = k;
  }
  return prefixed;
}

}  // namespace chutesim::cli
