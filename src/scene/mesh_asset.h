#pragma once
// A triangle mesh asset (the capsule surface), imported with assimp. Coordinates are in the
// structural frame, metres (the file's, placed by its MeshPlacement). Each OBJ group (or named mesh in other formats) becomes a
// zone, so contact and rendering can tell the heat shield from the backshell.
#include <array>
#include <string>
#include <vector>

#include "core/source_loc.h"
#include "core/vec.h"
#include "scene/mesh_placement.h"

namespace chutesim {

struct MeshZone {
  std::string name;
  std::vector<Vec3> vertices;                  // m, structural frame
  std::vector<std::array<int, 3>> triangles;   // indices into vertices
};

struct MeshAsset {
  std::vector<MeshZone> zones;  // in file order; zones of the same name are joined
};

// Loads `path` and places its vertices in the structural frame by `placement`; any failure
// (unreadable, malformed, no triangles, non-finite vertices) is an InputError at `where` carrying
// assimp's message.
MeshAsset loadMesh(const std::string& path, const SourceLoc& where, const MeshPlacement& placement = {});

// The largest diameter of the mesh about the structural x axis, 2 max sqrt(y^2 + z^2) (m).
double meshDiameter(const MeshAsset& mesh);

}  // namespace chutesim
