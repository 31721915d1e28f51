#pragma once
// Where the executive sends the renderer's snapshots (DESIGN.md convention 10): bodies, poses,
// risers and their tensions, canopy inflation, phase. The renderer never sees the simulation.
#include "snapshot/snapshot.h"

namespace chutesim {

class SnapshotSink {
 public:
  virtual ~SnapshotSink() = default;
  virtual void snapshot(const Snapshot& s) = 0;
};

}  // namespace chutesim
