#include "scene/mesh_asset.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "core/quoted_input.h"

namespace chutesim {
namespace {

MeshZone& zoneNamed(MeshAsset& asset, const std::string& name) {
  for (auto& z : asset.zones) {
    if (z.name == name) return z;
  }
  asset.zones.push_back(MeshZone{name, {}, {}});
  return asset.zones.back();
}

// Appends one assimp mesh's triangles (points and lines left by Triangulate are skipped).
void appendMesh(const aiMesh& mesh, MeshZone& zone, const std::string& path, const SourceLoc& where) {
  const int offset = static_cast<int>(zone.vertices.size());
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    const aiVector3D& v = mesh.mVertices[i];
    const Vec3 p(v.x, v.y, v.z);
    if (!p.allFinite()) {
      throw InputError(where, "cannot load mesh " + quotedInput(path, kQuotedPathChars) + ": zone '" + zone.name + "' has a non-finite vertex");
    }
    zone.vertices.push_back(p);
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    zone.triangles.push_back({offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                              offset + static_cast<int>(face.mIndices[2])});
  }
}

}  // namespace

MeshAsset loadMesh(const std::string& path, const SourceLoc& where, const MeshPlacement& placement) {
  Assimp::Importer importer;
  // Keep one mesh per group: without this, PreTransformVertices joins meshes sharing a material
  // and the OBJ groups (zones) would be lost.
  importer.SetPropertyBool(AI_CONFIG_PP_PTV_KEEP_HIERARCHY, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    throw InputError(where, "cannot load mesh " + quotedInput(path, kQuotedPathChars) + ": " + importer.GetErrorString());
  }
  MeshAsset asset;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    std::string name = mesh.mName.C_Str();
    if (name.empty()) name = "mesh" + std::to_string(m);
    appendMesh(mesh, zoneNamed(asset, name), path, where);
  }
  std::erase_if(asset.zones, [](const MeshZone& z) { return z.triangles.empty(); });
  if (asset.zones.empty()) throw InputError(where, "cannot load mesh " + quotedInput(path, kQuotedPathChars) + ": it has no triangles");
  if (!placement.identity()) {  // the shipped mesh is written in place: its vertices stay bit for bit
    for (MeshZone& z : asset.zones) {
      for (Vec3& v : z.vertices) v = placement.apply(v);
    }
  }
  return asset;
}

double meshDiameter(const MeshAsset& mesh) {
  double widest = 0;
  for (const MeshZone& z : mesh.zones) {
    for (const Vec3& v : z.vertices) widest = std::max(widest, std::hypot(v.y(), v.z()));
  }
  return 2 * widest;
}

}  // namespace chutesim
