#pragma once
// The capsule as drawn: the mesh asset's triangles with per-zone colours and crease-aware normals,
// unindexed (three vertices a triangle), in the structural frame.
#include <string>
#include <vector>

#include "core/vec.h"
#include "render/lit_vertex.h"
#include "scene/mesh_asset.h"

namespace chutesim::render {

// Albedo of a mesh zone by name (heat shield charcoal brown, backshell near white, forward bay
// cover steel blue, apex-side marker orange, fittings and RCS pods dark); unknown zones mid grey.
Vec3 capsuleZoneColor(const std::string& zone);

// Triangles of every zone, each corner's normal the area-weighted mean of the faces around that
// vertex whose normals lie within `crease_deg` of the corner's own face: smooth across the
// tessellation, sharp at the shoulder and the cone's edges.
std::vector<LitVertex> buildCapsuleVertices(const MeshAsset& mesh, double crease_deg = 28);

}  // namespace chutesim::render
