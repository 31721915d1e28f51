#pragma once
// The sanitizer build (CHUTESIM_SANITIZE) runs every test 10-30 times slower. Its purpose is memory
// and undefined-behaviour checking, for which one representative case of a long numerical study is
// enough; the Release suite runs the whole study and holds its numerical claims. Tests that sweep
// many long cases use kFullStudy to pick between the two.
namespace chutesim::test {
#ifdef CHUTESIM_SANITIZED
inline constexpr bool kFullStudy = false;
#else
inline constexpr bool kFullStudy = true;
#endif
}  // namespace chutesim::test
