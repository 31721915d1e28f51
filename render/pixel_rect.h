#pragma once
// A rectangle of pixels, rows top-down, half-open: [x0, x1) x [y0, y1).
namespace chutesim::render {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

}  // namespace chutesim::render
