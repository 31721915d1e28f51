#pragma once
// A small strict command-line parser: each verb is one table (VerbSpec) of its operands and
// options, from which parsing, the usage line and --help all come. Unknown options are errors
// (exit code 2), never ignored.
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace chutesim::cli {

// One option of a verb. The verb's table of these drives parsing, the usage line and --help.
struct OptionDecl {
  std::string name;        // without the leading dashes
  std::string value_name;  // what the value is, as help shows it ("DIR", "N", "HZ"); empty for a flag
  std::string help;
  bool repeatable = false;  // may be given more than once (values()); else a repeat is an error
  bool required = false;    // the verb needs it (shown without brackets in the usage line)
  bool takesValue() const { return !value_name.empty(); }
};

// What a verb takes besides its options.
enum class Operands { kNone, kOne, kOptionalOne, kOneOrMore };

// A verb's whole interface: its operands, its option table (--help is added), and the text of its
// help. parseVerb checks arguments against it; verbHelp writes the help from it.
struct VerbSpec {
  std::string name;     // "run"
  std::string summary;  // one line, for `chutesim --help`
  std::string operand;  // "SCENE", "DIR", as help and errors name it
  Operands operands = Operands::kOne;
  std::vector<OptionDecl> options;
  std::string description;               // the paragraphs after the usage lines, as written
  std::vector<std::string> other_forms;  // further usage lines, e.g. "chutesim render --from RUN_DIR --out FILE.mp4"
  std::vector<std::string> examples;     // whole command lines, shown under "examples:"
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
  // A decimal option within [lo, hi], or nothing when absent; a malformed or outside value is a
  // UsageError: "--NAME wants `what` from LO to HI, got 'text'".
  std::optional<double> decimalValue(const std::string& name, double lo, double hi, const std::string& what) const;

 private:
  std::map<std::string, std::string> m_options;
  std::map<std::string, std::vector<std::string>> m_repeated;
  std::vector<std::string> m_positional;
};

struct UsageError {
  std::string message;
};

// Parses `args` against the verb's table: unknown options, a repeat, a missing value, a missing
// required option or a wrong count of operands is a UsageError. With --help, prints verbHelp to
// stdout and returns nothing (the verb exits 0).
std::optional<Arguments> parseVerb(const std::vector<std::string>& args, const VerbSpec& spec);
// "usage: chutesim VERB ..." from the table (wrapped), the other forms, the description and one line
// per option.
std::string verbHelp(const VerbSpec& spec);

// Options several verbs share, each written once.
OptionDecl forceOption();    // --force: clear the tool's earlier files in the output folder first
OptionDecl threadsOption();  // --threads T: worker threads
// Groups of options one after another, for a table that takes a shared group.
std::vector<OptionDecl> optionGroups(std::initializer_list<std::vector<OptionDecl>> groups);

// The items of a comma-separated option value ("a,b" -> {"a", "b"}; "" -> {""}).
std::vector<std::string> commaList(const std::string& text);
// A release strategy name (sdr/strategy_names.h); UsageError naming `option`.
void requireStrategyName(const std::string& name, const std::string& option);

}  // namespace chutesim::cli
