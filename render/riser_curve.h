#pragma once
// How a riser is drawn: straight and coloured by tension when taut, a grey sagging curve when slack.
#include <vector>

#include "core/vec.h"
#include "snapshot/snapshot.h"

namespace chutesim::render {

// Blue (no load) -> yellow (half scale) -> red (`full_scale_N` and above), linear 0..1 RGB.
Vec3 riserTensionColor(double tension_N, double full_scale_N);
// The colour of a slack riser.
Vec3 slackRiserColor();
// The colour of a riser line's segments that touch the capsule (issue 7): pure red, wider.
Vec3 riserContactColor();

// Points from end a to end b: the straight chord when taut (or when the rest length is not longer
// than the chord); when slack, a parabola of the same arc length as the rest length, sagging
// downward in the vertical plane through the chord (sag h from arc ~ c + 8 h^2 / (3 c)).
std::vector<Vec3> riserPolyline(const RiserSnapshot& riser, int segments = 24);

}  // namespace chutesim::render
