#pragma once
// How a snatch is resolved in time, for both riser forms (riser_constraint.h, riser_line.h): a step
// in which a slack riser reaches its length, and the kTimeConstants axial time constants after it,
// are flown by the world in substeps of at most 1/kSubstepsPerTimeConstant of
//   tau = min(1 / (c w), 1 / sqrt(k w))
// (w the inverse effective mass of the ends along the riser): backward Euler's first-order error on
// the snatch peak is about h / tau, 1 % here.
#include <algorithm>
#include <cmath>

#include "physics/body_types.h"

namespace chutesim::snatch {

constexpr double kTimeConstants = 6;
// A riser's ends reach its length (the snatch begins) when the chord between them comes within this
// fraction of it: a line laid in a bow by the air takes up its load over the last of its
// straightening, before the chord is all of its length; a two-point riser pulls only at its length.
constexpr double kReachFraction = 0.99;
constexpr double kSubstepsPerTimeConstant = 100;

// The riser's fastest axial time constant between ends of inverse effective mass w (s).
inline double timeConstant(const RiserParams& riser, double w) {
  const double c = riser.damping_Nspm * w, k = riser.stiffness_Npm * w;
  double tau = c > 0 ? 1 / c : 1e30;
  if (k > 0) tau = std::min(tau, 1 / std::sqrt(k));
  return tau;
}

}  // namespace chutesim::snatch
