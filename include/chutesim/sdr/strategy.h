#pragma once
// The one interface of every release strategy. Flight-software rules (src/sdr/README.md):
// bounded loops, no heap allocation after construction, no exceptions, bad input is an event and
// never a release by itself, release forced at window close.
//
// The executive calls step() once per frame of the strategy's rate from drogue line stretch on
// (so that trackers have history when the window opens) until the strategy commands release; a
// release is honoured only while the window is open.
#include <memory>

#include "chutesim/sdr/decision.h"
#include "chutesim/sdr/nav_state.h"

namespace chutesim::sdr {

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual const char* name() const = 0;
  // Forget everything: a new case starts.
  virtual void reset() = 0;
  virtual Decision step(const NavState& nav) = 0;
  // A copy of the strategy in its present state: a checkpoint for analysis (the shared ride of a
  // campaign branches every strategy at window open). It allocates, so it is never called in a frame.
  virtual std::unique_ptr<Strategy> clone() const = 0;
};

// True when every input is finite and inside the physical ranges the strategies assume
// (alpha in [0, 2 pi), |beta| <= pi/2, |rates| < 20 rad/s, qbar in [0, 1e6] Pa, V in [0, 2000] m/s).
bool navStateValid(const NavState& nav);

// The release forced at window close: true when the window is open and less than one frame
// (`period_s`) is left, so the last frame before close commands it.
bool windowClosing(const NavState& nav, double period_s);

// REQ-GEN-2, the screen of a predicting strategy's frame: true when navStateValid(nav); else the
// frame raises kEventInvalidInput. A valid frame reports its RSS rate sqrt(q^2 + r^2).
bool screenFrame(const NavState& nav, Decision& d);

// REQ-GEN-3: when nothing else has released this frame, the last frame before the window closes
// forces it (kForcedAtClose, kEventForcedAtClose), whatever the input.
void applyForcedClose(const NavState& nav, double period_s, Decision& d);

}  // namespace chutesim::sdr
