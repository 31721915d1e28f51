// The strict doctest main shared by every test executable (DESIGN.md convention 9):
//  - floating-point invalid operations, division by zero and overflow trap (SIGFPE), so a NaN born
//    anywhere in a tested path fails the test where it is born;
//  - a warning logged through core/log fails the running test unless an ExpectWarnings is alive.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>
#include <fenv.h>

#include "core/log.h"
#include "strict_test.h"

namespace chutesim::test {
namespace {

ExpectWarnings* g_expect = nullptr;
constexpr int kTraps = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

void strictSink(const std::string& message) {
  if (g_expect) {
    g_expect->add(message);
    return;
  }
  FAIL_CHECK("unexpected warning: " << message);
}

}  // namespace

ExpectWarnings::ExpectWarnings() : m_previous(g_expect) { g_expect = this; }
ExpectWarnings::~ExpectWarnings() { g_expect = m_previous; }

int enabledFpTraps() { return fegetexcept(); }
void setFpTraps(int mask) {
  fedisableexcept(FE_ALL_EXCEPT);
  feclearexcept(FE_ALL_EXCEPT);
  if (mask) feenableexcept(mask);
}

}  // namespace chutesim::test

int main(int argc, char** argv) {
  chutesim::setWarningSink(&chutesim::test::strictSink);
  chutesim::test::setFpTraps(chutesim::test::kTraps);
  doctest::Context context;
  context.applyCommandLine(argc, argv);
  return context.run();
}
