#pragma once
// Unit meshes for canopies: a gored parachute dome and a packed bag. Scaled and placed per canopy
// by a model matrix, so they are uploaded once.
#include <vector>

#include "render/lit_vertex.h"

namespace chutesim::render {

// A dome with `gores` gores: mouth (skirt) on z = 0, apex at z = 1, largest radius 1, a small vent
// at the apex, each gore bulging between its seams. Open: draw it double-sided. color[0] is the
// gore's parity (0, 1, 0, ...), which the shader maps to the canopy's two colours.
std::vector<LitVertex> buildCanopyDome(int gores, int rings = 14, int strips_per_gore = 4);

// Where seam `k` of `gores` meets the skirt, on the unit dome (x, y; z = 0).
void domeSkirtPoint(int gores, int k, float& x, float& y);

// A closed unit cube centred on the origin (edges along the axes), outward normals, white.
std::vector<LitVertex> buildUnitBox();

}  // namespace chutesim::render
