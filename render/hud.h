#pragma once
// The heads-up display over one view: run label, time, phase, altitude, airspeed, body rates, the
// total angle of attack as a number and on a dial (90 deg and the trim region marked), the release
// window and release markers, and "APEX FORWARD" in large red when alpha_total < 90 deg.
// Text is FreeType glyphs from one atlas texture, drawn with solid panels as alpha-blended quads.
#include <memory>
#include <string>

#include <vector>

#include "render/pixel_rect.h"
#include "render/run_label.h"
#include "snapshot/snapshot.h"

namespace chutesim::render {

class Hud {
 public:
  // Needs a current GL context; fonts as in FontAtlas (a missing file is a std::runtime_error).
  Hud(const std::string& font_path, const std::string& bold_font_path);
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  // Draws over the current GL viewport, which is a view of `view_width` x `view_height` px. With
  // `covered`, appends the box of every shape it drew (view px, rows top-down).
  void draw(const Snapshot& snapshot, const RunLabel& label, int view_width, int view_height,
            std::vector<PixelRect>* covered = nullptr);

  // The text size the HUD uses for a view, px (readable from 640x360 up).
  static int textSize(int view_width, int view_height);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace chutesim::render
