#pragma once
// Antialiasing by a pass over the finished frame, in place of multisampling (issue 19). The views are
// drawn once per pixel; this pass then finds the pixels on a contrast edge and blends each with its
// neighbour across the edge by the fraction a straight edge through there would cover. It runs on
// the CPU over the frame read back from OSMesa and touches only edge pixels: under llvmpipe any
// full-frame shader pass costs more (a one-tap copy pass alone cost 5 ms of a 13 ms 1280x720
// frame), and 4x multisampling 10 ms (docs/rendering.md has the figures and a side-by-side still).
//
// The method is that of T. Lottes, "FXAA" (NVIDIA white paper, 2009; the quality variant of FXAA
// 3.11): find where the luma has an edge, which way it runs and on which side of the pixel, search
// along it for its two ends, and move the pixel across the edge by the covered fraction that those
// ends give (edge_antialias.cpp has the steps). The code is written for this project.
#include <cstdint>
#include <vector>

#include "render/image.h"
#include "render/pixel_rect.h"

namespace chutesim::render {

// One picture to antialias on its own: no tap reads outside `area`, and the pixels in `holes` (an
// inset drawn over it) are left as drawn.
struct EdgeArea {
  PixelRect area;
  std::vector<PixelRect> holes;
};

class EdgeAntialias {
 public:
  // Antialiases `areas` of `frame` in place. `keep` (frame-sized, top-down, or empty) marks pixels
  // to leave as drawn: the HUD, drawn after the views. Scratch storage is kept between frames.
  void apply(Image& frame, const std::vector<EdgeArea>& areas, const std::vector<std::uint8_t>& keep);

 private:
  void applyArea(Image& frame, const EdgeArea& area, const std::vector<std::uint8_t>& keep);
  Image m_source;             // the frame as drawn: every tap reads it
  std::vector<float> m_luma;  // the area's lumas, row by row
};

}  // namespace chutesim::render
