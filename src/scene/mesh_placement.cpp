#include "scene/mesh_placement.h"

#include <sstream>
#include <vector>

namespace chutesim {

std::string parseMeshAxes(const std::string& text, Mat3& out) {
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(spaced);
  std::vector<Vec3> axes;
  for (std::string word; in >> word;) {
    double sign = 1;
    if (word.size() == 2 && (word[0] == '+' || word[0] == '-')) {
      sign = word[0] == '-' ? -1 : 1;
      word = word.substr(1);
    }
    if (word != "x" && word != "y" && word != "z") {
      return "each axis is one of x, y, z with an optional sign, got '" + word + "'";
    }
    axes.push_back(sign * Vec3::Unit(word[0] - 'x'));
  }
  if (axes.size() != 3) return "three axes, for the file's x, y and z";
  Mat3 m;
  for (int i = 0; i < 3; ++i) m.col(i) = axes[static_cast<size_t>(i)];
  if (std::abs(m.determinant() - 1.0) > 1e-12) {
    return "the axes must be a right-handed set (each of x, y, z once; an odd number of signs or swaps mirrors the mesh)";
  }
  out = m;
  return "";
}

}  // namespace chutesim
