#include "cli/arguments.h"

#include <charconv>

#include "core/quoted_input.h"
#include "sdr/strategy_names.h"

namespace chutesim::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<OptionDecl>& decls) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      m_positional.push_back(a);
      continue;
    }
    std::string name = a.substr(2);
    std::optional<std::string> inline_value;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionDecl* decl = nullptr;
    for (const OptionDecl& d : decls) {
      if (d.name == name) decl = &d;
    }
    if (!decl) throw UsageError{"unknown option --" + name};
    if (!decl->takes_value) {
      if (inline_value) throw UsageError{"option --" + name + " takes no value"};
      m_options[name] = "";
      continue;
    }
    if (m_options.count(name) && !decl->repeatable) throw UsageError{"option --" + name + " given twice"};
    if (inline_value) {
      m_options[name] = *inline_value;
    } else if (i + 1 < args.size()) {
      m_options[name] = args[++i];
    } else {
      throw UsageError{"option --" + name + " needs a value"};
    }
    m_repeated[name].push_back(m_options[name]);
  }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  const auto it = m_options.find(name);
  if (it == m_options.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Arguments::values(const std::string& name) const {
  const auto it = m_repeated.find(name);
  return it == m_repeated.end() ? std::vector<std::string>{} : it->second;
}

unsigned long long Arguments::unsignedValue(const std::string& name, unsigned long long fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  unsigned long long out = 0;
  const auto res = std::from_chars(v->data(), v->data() + v->size(), out);
  if (res.ec != std::errc() || res.ptr != v->data() + v->size() || v->empty()) {
    throw UsageError{"option --" + name + " wants a whole number, got " + quotedInput(*v)};
  }
  return out;
}

long long Arguments::boundedValue(const std::string& name, long long fallback, long long lo, long long hi) const {
  if (!value(name)) return fallback;
  const unsigned long long v = unsignedValue(name, 0);
  if (v < static_cast<unsigned long long>(lo) || v > static_cast<unsigned long long>(hi)) {
    throw UsageError{"option --" + name + " must be " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                     std::to_string(v)};
  }
  return static_cast<long long>(v);
}

std::string optionsHelp(const std::vector<OptionDecl>& decls) {
  std::string out;
  for (const OptionDecl& d : decls) {
    std::string left = "  --" + d.name + (d.takes_value ? " VALUE" : "");
    if (left.size() < 24) left.resize(24, ' ');
    out += left + " " + d.help + "\n";
  }
  return out;
}

std::vector<std::string> commaList(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

void requireStrategyName(const std::string& name, const std::string& option) {
  if (sdr::isStrategyName(name)) return;
  throw UsageError{option + ": unknown strategy " + quotedInput(name) + " (time, baseline, modified, predictor, oracle)"};
}

}  // namespace chutesim::cli
