#include "physics/block_tridiagonal.h"

#include <algorithm>

namespace chutesim {

void BlockTridiagonal::resize(int n) {
  const size_t s = static_cast<size_t>(n);
  m_diag.assign(s, Mat3::Identity());
  m_lower.assign(s, Mat3::Zero());
  m_upper.assign(s, Mat3::Zero());
  m_rhs.assign(s, Vec3::Zero());
  m_c.assign(s, Mat3::Zero());
  m_d.assign(s, Vec3::Zero());
}

// Forward: c_i = M_i^-1 U_i and d_i = M_i^-1 (r_i - L_i d_{i-1}) with M_i = D_i - L_i c_{i-1};
// back: x_i = d_i - c_i x_{i+1}.
void BlockTridiagonal::solve(std::vector<Vec3>& x, int coupled) {
  x.resize(m_diag.size());
  const size_t n = static_cast<size_t>(std::clamp(coupled, 0, size()));
  for (size_t i = n; i < m_diag.size(); ++i) x[i] = m_rhs[i];
  if (n == 0) return;
  for (size_t i = 0; i < n; ++i) {
    Mat3 m = m_diag[i];
    Vec3 r = m_rhs[i];
    if (i > 0) {
      m -= m_lower[i] * m_c[i - 1];
      r -= m_lower[i] * m_d[i - 1];
    }
    const Mat3 inv = m.inverse();
    m_c[i] = i + 1 < n ? Mat3(inv * m_upper[i]) : Mat3::Zero();
    m_d[i] = inv * r;
  }
  x[n - 1] = m_d[n - 1];
  for (size_t i = n - 1; i-- > 0;) x[i] = m_d[i] - m_c[i] * x[i + 1];
}

}  // namespace chutesim
