#pragma once
// A block-tridiagonal linear system with 3x3 blocks, solved by block Thomas elimination in O(n):
//   lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i],   i = 0 .. n-1
// (lower[0] and upper[n-1] are not read). A riser line's implicit step is such a system: each node
// couples only to its two neighbours (engine-notes.md: the robust way to step a chain at 5 ms).
// No pivoting across blocks: the line's systems are block diagonally dominant (mass plus the
// springs' own stiffness on the diagonal), for which the elimination is stable.
#include <vector>

#include "core/vec.h"

namespace chutesim {

class BlockTridiagonal {
 public:
  void resize(int n);
  int size() const { return static_cast<int>(m_diag.size()); }
  Mat3& diag(int i) { return m_diag[static_cast<size_t>(i)]; }
  Mat3& lower(int i) { return m_lower[static_cast<size_t>(i)]; }
  Mat3& upper(int i) { return m_upper[static_cast<size_t>(i)]; }
  Vec3& rhs(int i) { return m_rhs[static_cast<size_t>(i)]; }
  // Solves into x (resized to n). The blocks are left as they were; only the scratch is written.
  // Rows from `coupled` on are taken to be identity rows that couple to nothing (diag I, lower and
  // upper zero, and upper[coupled - 1] zero): their x is their rhs, and the elimination stops before
  // them (a riser line's nodes still in the bag).
  void solve(std::vector<Vec3>& x, int coupled);
  void solve(std::vector<Vec3>& x) { solve(x, size()); }

 private:
  std::vector<Mat3> m_diag, m_lower, m_upper;
  std::vector<Vec3> m_rhs;
  std::vector<Mat3> m_c;  // scratch: eliminated upper blocks
  std::vector<Vec3> m_d;  // scratch: eliminated right-hand sides
};

}  // namespace chutesim
