#pragma once
// The one number parser for files chutesim reads back (issue 13): campaign rows, shards, resume
// files, stress sweeps, recorded runs. A value that is not a number, not whole, or out of the range
// the caller can use is an InputError at its file, line and column, quoting at most 60 characters
// of it, never a bare std::stod exception or a number that sizes an allocation.
#include <string_view>

#include "core/source_loc.h"

namespace chutesim {

enum class NonFinite { kRefused, kAllowed };  // "nan", "inf": a value a writer may leave (not landed)

// The whole of `text` as a double (std::from_chars: no locale, no leading space, no trailing text).
double checkedNumber(std::string_view text, const SourceLoc& at, NonFinite rule = NonFinite::kRefused);

// The whole of `text` as a decimal integer in [lo, hi].
long long checkedInteger(std::string_view text, const SourceLoc& at, long long lo, long long hi);

}  // namespace chutesim
