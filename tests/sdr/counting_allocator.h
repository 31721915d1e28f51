#pragma once
// A counting global allocator for the sdr test binary: every operator new in this executable
// increments a counter, so a test can prove that flight-software calls allocate nothing.
#include <cstddef>

namespace chutesim::test {
std::size_t allocationCount();
}  // namespace chutesim::test
