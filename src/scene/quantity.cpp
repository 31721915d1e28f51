#include "scene/quantity.h"

#include <charconv>
#include <cmath>

#include "core/input_error.h"
#include "core/quoted_input.h"

namespace chutesim {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

std::string quoted(std::string_view s) { return quotedInput(s); }

}  // namespace

std::string unitsOf(Dimension d) { return knownUnits(d); }

NumberWithUnit splitQuantity(const std::string& text, const std::string& attribute, const SourceLoc& loc) {
  const std::string_view s = trim(text);
  const std::string head = "attribute '" + attribute + "'";
  if (s.empty()) throw InputError(loc, head + " is empty (expected a number, optionally with a unit)");
  // from_chars does not take a leading '+'; allow it as people write it.
  std::string_view digits = s;
  if (digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end == digits.data()) {
    if (ec == std::errc::result_out_of_range) throw InputError(loc, head + ": " + quoted(s) + " is out of the range of a double");
    throw InputError(loc, head + ": " + quoted(s) + " is not a number (expected e.g. \"12.5\" or \"12.5 ft\")");
  }
  if (!std::isfinite(value)) {
    throw InputError(loc, head + ": " + quoted(s) + " is not a finite number (NaN and infinity are not allowed)");
  }
  const std::string_view rest_raw(end, static_cast<std::size_t>(digits.data() + digits.size() - end));
  const std::string_view rest = trim(rest_raw);
  NumberWithUnit out{value, std::string(rest)};
  if (rest.empty()) return out;
  for (char c : rest) {
    if (isSpace(c)) {
      throw InputError(loc, head + ": trailing junk in " + quoted(s) + " (expected a number and at most one unit)");
    }
  }
  // A unit glued to the number ("100ft") is fine; anything else glued to it ("12.5.3", "9300kg5")
  // is junk rather than an unknown unit.
  if (!isSpace(rest_raw.front()) && !lookupUnit(rest).has_value()) {
    throw InputError(loc, head + ": trailing junk " + quoted(rest) + " after the number in " + quoted(s));
  }
  return out;
}

Quantity parseQuantity(const std::string& text, Dimension d, std::string_view default_unit,
                       const std::string& attribute, const SourceLoc& loc) {
  const NumberWithUnit nu = splitQuantity(text, attribute, loc);
  const std::string unit = nu.unit.empty() ? std::string(default_unit) : nu.unit;
  const auto info = lookupUnit(unit);
  const std::string expected = std::string(dimensionName(d)) + " (units: " + unitsOf(d) + ")";
  if (!info) {
    throw InputError(loc, "attribute '" + attribute + "': unknown unit " + quotedInput(unit) + " for " + expected);
  }
  if (info->dimension != d) {
    throw InputError(loc, "attribute '" + attribute + "': unit " + quotedInput(unit) + " is of " +
                              std::string(dimensionName(info->dimension)) + ", not " + expected);
  }
  return Quantity{nu.number * info->toSi, unit, info->toSi};
}

long long parseInteger(const std::string& text, const std::string& attribute, const SourceLoc& loc) {
  const std::string_view s = trim(text);
  const std::string head = "attribute '" + attribute + "'";
  if (s.empty()) throw InputError(loc, head + " is empty (expected a whole number)");
  std::string_view digits = s;
  if (digits.front() == '+') digits.remove_prefix(1);
  long long value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    throw InputError(loc, head + ": " + quoted(s) + " is not a whole number (no decimals, exponents or units)");
  }
  return value;
}

}  // namespace chutesim
