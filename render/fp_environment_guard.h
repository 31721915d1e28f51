#pragma once
// Mesa's llvmpipe (shader compiler and rasterizer) may raise floating-point exceptions inside GL
// calls. While a guard is alive, exceptions do not trap; on destruction the caller's environment
// (trap mask and flags) is restored as it was, so flags raised inside GL are discarded rather than
// re-raised. Every renderer entry point that reaches GL holds one.
#include <cfenv>

namespace chutesim::render {

class FpEnvironmentGuard {
 public:
  FpEnvironmentGuard() { std::feholdexcept(&m_saved); }
  ~FpEnvironmentGuard() { std::fesetenv(&m_saved); }
  FpEnvironmentGuard(const FpEnvironmentGuard&) = delete;
  FpEnvironmentGuard& operator=(const FpEnvironmentGuard&) = delete;

 private:
  std::fenv_t m_saved;
};

}  // namespace chutesim::render
