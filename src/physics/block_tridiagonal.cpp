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

namespace {

// The adjugate (transposed cofactors) of m: m adj(m) = det(m) I.
Mat3 adjugate(const Mat3& m) {
  Mat3 a;
  a(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
  a(0, 1) = m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2);
  a(0, 2) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
  a(1, 0) = m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2);
  a(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0);
  a(1, 2) = m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2);
  a(2, 0) = m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0);
  a(2, 1) = m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1);
  a(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  return a;
}

}  // namespace

// Forward: c_i = M_i^-1 U_i and d_i = M_i^-1 (r_i - L_i d_{i-1}) with M_i = D_i - L_i c_{i-1};
// back: x_i = d_i - c_i x_{i+1}. M_i^-1 is adj(M_i) / det(M_i), the products taken with the
// adjugate and scaled after, so the division runs beside them rather than before them (the
// elimination is a chain from row to row: its latency is its cost).
void BlockTridiagonal::solve(std::vector<Vec3>& x, int coupled) {
  x.resize(m_diag.size());
  const size_t n = static_cast<size_t>(std::clamp(coupled, 0, size()));
  for (size_t i = n; i < m_diag.size(); ++i) x[i] = m_rhs[i];
  if (n == 0) return;
  for (size_t i = 0; i < n; ++i) {
    Mat3 m = m_diag[i];
    Vec3 r = m_rhs[i];
    if (i > 0) {
      m.noalias() -= m_lower[i] * m_c[i - 1];
      r.noalias() -= m_lower[i] * m_d[i - 1];
    }
    const Mat3 adj = adjugate(m);
    const double inverse_det = 1.0 / (m(0, 0) * adj(0, 0) + m(0, 1) * adj(1, 0) + m(0, 2) * adj(2, 0));
    if (i + 1 < n) {
      Mat3 c;
      c.noalias() = adj * m_upper[i];
      m_c[i] = c * inverse_det;
    } else {
      m_c[i].setZero();
    }
    Vec3 d;
    d.noalias() = adj * r;
    m_d[i] = d * inverse_det;
  }
  x[n - 1] = m_d[n - 1];
  for (size_t i = n - 1; i-- > 0;) x[i].noalias() = m_d[i] - m_c[i] * x[i + 1];
}

}  // namespace chutesim
