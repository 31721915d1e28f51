#pragma once
// "Did you mean": the known name nearest to a mistyped one, as git suggests a verb. Near means an
// edit distance (insertions, deletions, substitutions and swaps of neighbours) of at most a third of
// the longer name, and at least 1; or the given name is the start of exactly one known name.
#include <string>
#include <vector>

namespace chutesim::cli {

// The suggestion, or empty when no known name is near.
std::string nearestName(const std::string& given, const std::vector<std::string>& known);

}  // namespace chutesim::cli
