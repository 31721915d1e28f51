#pragma once
// A small strict command-line parser: positional arguments and --options, each option declared
// with whether it takes a value. Unknown options are errors (exit code 2), never ignored.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace chutesim::cli {

struct OptionDecl {
  std::string name;   // without the leading dashes
  bool takes_value = false;
  std::string help;
  bool repeatable = false;  // may be given more than once (values()); else a repeat is an error
};

class Arguments {
 public:
  // Throws UsageError for unknown options or a missing value.
  Arguments(const std::vector<std::string>& args, const std::vector<OptionDecl>& decls);
  bool has(const std::string& name) const { return m_options.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;  // the last one given
  std::vector<std::string> values(const std::string& name) const;   // every one, in order
  const std::vector<std::string>& positional() const { return m_positional; }
  // An unsigned integer option, or the fallback; UsageError if malformed.
  unsigned long long unsignedValue(const std::string& name, unsigned long long fallback) const;
  // The same, within [lo, hi] (a value outside is a UsageError naming the range, never a wrapped one).
  long long boundedValue(const std::string& name, long long fallback, long long lo, long long hi) const;

 private:
  std::map<std::string, std::string> m_options;
  std::map<std::string, std::vector<std::string>> m_repeated;
  std::vector<std::string> m_positional;
};

struct UsageError {
  std::string message;
};

std::string optionsHelp(const std::vector<OptionDecl>& decls);

// The items of a comma-separated option value ("a,b" -> {"a", "b"}; "" -> {""}).
std::vector<std::string> commaList(const std::string& text);
// A release strategy name (time, baseline, modified, predictor, oracle); UsageError naming `option`.
void requireStrategyName(const std::string& name, const std::string& option);

}  // namespace chutesim::cli
