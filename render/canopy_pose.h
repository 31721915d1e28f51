#pragma once
// Where and how big a canopy is drawn, from its snapshot and its riser: a pure function, shared by
// the scene renderer and the wide camera (which frames what is drawn).
#include "core/vec.h"
#include "snapshot/snapshot.h"

namespace chutesim::render {

struct CanopyPose {
  bool visible = false;        // present and drawable
  bool packed = false;         // still in its bag: drawn as a small box at the bag position
  Vec3 axis = Vec3::UnitZ();   // unit, from the mouth toward the apex (away from the capsule, downwind)
  Vec3 confluence_m = Vec3::Zero();   // where the suspension lines meet the riser (world)
  Vec3 skirt_centre_m = Vec3::Zero(); // centre of the mouth (world)
  double radius_m = 0;         // dome's largest radius: half the projected diameter
  double height_m = 0;         // mouth to apex along the axis (reefed canopies are longer)
  double bag_size_m = 0.5;     // edge of the packed bag

  // A sphere around everything drawn for the canopy (dome, lines, bag).
  Vec3 boundCentre() const;
  double boundRadius() const;
};

// The active riser of the canopy labelled `label`, or nullptr.
const RiserSnapshot* activeRiserOf(const Snapshot& snapshot, const std::string& label);

// The apex points along the riser (capsule end to canopy end) when one is active, else downwind
// (-air_velocity), else up. The suspension lines meet at the riser's canopy end (the canopy body
// position when no riser is active); the dome sits one line length beyond it.
CanopyPose canopyPose(const CanopySnapshot& canopy, const Snapshot& snapshot);

// Suspension line length for a canopy of full projected diameter `full_diameter_m`, m.
double suspensionLineLength(double full_diameter_m);

}  // namespace chutesim::render
