#pragma once
// The vertex of every lit mesh (capsule, canopy domes, packed bags): 40 bytes, interleaved.

namespace chutesim::render {

struct LitVertex {
  float position[3];  // model frame, m (or unit-less for the unit canopy mesh)
  float normal[3];    // unit, model frame
  float color[3];     // albedo, linear 0..1; for canopies color[0] is the gore's colour index (0 or 1)
  float emission;     // fraction of the albedo added regardless of light (markers that must always read)
};

}  // namespace chutesim::render
