#include "sim/model.h"

#include <stdexcept>

#include "core/input_error.h"
#include "physics/capsule_contact_shape.h"
#include "scene/mesh_asset.h"

namespace chutesim {
namespace {

// The capsule's contact surface, from its mesh's groups (the zones). `where`: the first <line>.
std::shared_ptr<const ContactShape> contactSurface(const ScenarioSpec& scene, const SourceLoc& where) {
  if (scene.vehicle.mesh.empty()) {
    throw InputError(where, "a riser <line> touches the capsule's surface: the vehicle needs a <mesh>");
  }
  const MeshAsset mesh = loadMesh(scene.vehicle.mesh, where, scene.vehicle.mesh_placement);
  std::vector<ZoneTriangles> zones;
  for (const MeshZone& z : mesh.zones) zones.push_back(zoneTriangles(z.name, z.vertices, z.triangles));
  try {
    return std::make_shared<CapsuleContactShape>(zones);
  } catch (const std::invalid_argument& e) {
    throw InputError(where, scene.vehicle.mesh + ": " + e.what());
  }
}

const SourceLoc* firstLine(const ScenarioSpec& scene) {
  for (const ParachuteSpec& p : scene.parachutes) {
    if (p.riser.line) return &p.riser.line->loc;
  }
  return nullptr;
}

}  // namespace

bool Model::hasRiserLines() const { return firstLine(scene) != nullptr; }

Model buildModel(const ScenarioSpec& scene, const CapsuleAero* tables, std::shared_ptr<const ContactShape> contact) {
  Model m{scene, tables ? tables->withSpec(scene.vehicle.aero) : CapsuleAero::load(scene.vehicle.aero),
          Atmosphere(scene.atmosphere),
          WindProfile(scene.wind), {}, {}, nullptr};
  if (const SourceLoc* line = firstLine(scene)) m.capsule_contact = contact ? contact : contactSurface(scene, *line);
  m.derived = deriveQuantities(scene, m.aero);
  const VehicleSpec& v = scene.vehicle;
  m.energy.reference_area_m2 = v.aero.reference_area_m2;
  m.energy.reference_length_m = v.aero.reference_length_m;
  m.energy.cm_alpha_per_rad = m.derived.cm_alpha_per_rad;
  m.energy.cn_beta_per_rad = m.derived.cn_beta_per_rad;
  m.energy.alpha_trim_rad = m.derived.trim_alpha_deg * kDegToRad;
  m.energy.beta_trim_rad = m.derived.trim_beta_deg * kDegToRad;
  m.energy.iyy_kgm2 = v.inertia_kgm2(1, 1);
  m.energy.izz_kgm2 = v.inertia_kgm2(2, 2);
  return m;
}

}  // namespace chutesim
