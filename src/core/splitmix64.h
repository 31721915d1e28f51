#pragma once
// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014):
// a Weyl sequence of step kSplitMix64Gamma, each value mixed by the variant-13 finaliser (Stafford's
// Mix13). The one home of its constants: the turbulence's random stream, and the seed derivations of
// a case (mc/campaign) and of each component of a run (DESIGN.md convention 7).
#include <cstdint>

namespace chutesim {

constexpr std::uint64_t kSplitMix64Gamma = 0x9E3779B97F4A7C15ULL;  // 2^64 / golden ratio, odd

// The finaliser alone: a bijection of 64-bit words that spreads every input bit over the output.
constexpr std::uint64_t splitMix64Finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// One step of the generator: advance the Weyl sequence, then finalise.
constexpr std::uint64_t splitMix64Next(std::uint64_t& state) {
  state += kSplitMix64Gamma;
  return splitMix64Finalise(state);
}

}  // namespace chutesim
