#pragma once
// Parsing of attribute values: "100 ft", "9300", "1e-3 s". A value is a finite number, optionally
// followed by one unit symbol from core/units; nothing else (DESIGN.md convention 3).
#include <string>
#include <string_view>

#include "core/source_loc.h"
#include "core/units.h"

namespace chutesim {

struct NumberWithUnit {
  double number = 0.0;
  std::string unit;  // as written; empty when the value has none
};

// Splits `text` into number and unit. Throws InputError at `loc` (naming `attribute`) for an empty
// value, something that is not a number, NaN or infinity, or trailing junk.
NumberWithUnit splitQuantity(const std::string& text, const std::string& attribute, const SourceLoc& loc);

struct Quantity {
  double si = 0.0;         // value in SI
  std::string unit;        // the unit it was read in (written, or the default)
  double unit_to_si = 1.0; // SI = number * unit_to_si
};

// Parses a quantity of dimension `d`; a value without a unit is in `default_unit`. Throws
// InputError for an unknown unit or a unit of another dimension, listing the units allowed.
Quantity parseQuantity(const std::string& text, Dimension d, std::string_view default_unit,
                       const std::string& attribute, const SourceLoc& loc);

// A whole number without unit. Throws InputError otherwise.
long long parseInteger(const std::string& text, const std::string& attribute, const SourceLoc& loc);

// The unit symbols of a dimension for messages ("m, km, ft, ..."), "1, %" for dimensionless.
std::string unitsOf(Dimension d);

}  // namespace chutesim
