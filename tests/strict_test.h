#pragma once
// The strict test main's contract (tests/test_main.cpp): floating-point invalid operations,
// division by zero and overflow trap where they happen, and a warning the code logs fails the
// running test, unless the test holds an ExpectWarnings for it.
#include <string>
#include <vector>

namespace chutesim::test {

// While alive, warnings are collected here instead of failing the test.
class ExpectWarnings {
 public:
  ExpectWarnings();
  ~ExpectWarnings();
  ExpectWarnings(const ExpectWarnings&) = delete;
  ExpectWarnings& operator=(const ExpectWarnings&) = delete;
  const std::vector<std::string>& seen() const { return m_seen; }
  void add(const std::string& message) { m_seen.push_back(message); }

 private:
  ExpectWarnings* m_previous;
  std::vector<std::string> m_seen;
};

// Runs f with the floating-point traps off (for a test that checks what happens to a NaN input).
template <class F>
void withoutFpTraps(F&& f);

int enabledFpTraps();
void setFpTraps(int mask);

template <class F>
void withoutFpTraps(F&& f) {
  // The traps come back however f ends, a thrown exception (CHECK_THROWS) included.
  struct Restore {
    int saved;
    ~Restore() { setFpTraps(saved); }
  } restore{enabledFpTraps()};
  setFpTraps(0);
  f();
}

}  // namespace chutesim::test
