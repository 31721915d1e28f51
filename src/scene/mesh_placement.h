#pragma once
// Where a mesh file's coordinates sit in the structural frame (issue 18): a file written in another
// unit, at another scale, with its axes another way round, or with its origin elsewhere, as CAD
// exports are. `<mesh file=... unit="mm" scale="1" axes="x y z" x="0" y="0" z="0"/>`:
//   p_structural = A (scale * unit * p_file) + unit * (x, y, z)
// where A maps the file's axes to the structural ones (a signed permutation, right-handed).
#include <string>

#include "core/vec.h"

namespace chutesim {

struct MeshPlacement {
  double unit_m = 1.0;              // metres per unit of the file's coordinates (and of the offset)
  double scale = 1.0;               // times the coordinates
  Mat3 axes = Mat3::Identity();     // columns: the structural axis each of the file's x, y, z maps to
  std::string axes_text = "x y z";  // as written in <mesh axes>
  Vec3 offset_m = Vec3::Zero();     // the file's origin in the structural frame

  Vec3 apply(const Vec3& file) const { return axes * (scale * unit_m * file) + offset_m; }
  bool identity() const { return unit_m == 1.0 && scale == 1.0 && axes == Mat3::Identity() && offset_m == Vec3::Zero(); }
};

// The axes of `text`: three of +x -x +y -y +z -z (the sign of + optional), separated by spaces or
// commas, the structural axes the file's x, y and z become; they must be a right-handed set.
// Returns the empty string and sets `out`, or says what is wrong.
std::string parseMeshAxes(const std::string& text, Mat3& out);

}  // namespace chutesim
