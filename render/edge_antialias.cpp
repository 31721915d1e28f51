#include "render/edge_antialias.h"

#include <algorithm>
#include <cmath>

namespace chutesim::render {
namespace {

// Lottes' published defaults for the quality variant: an edge needs a local luma range of at least
// 1/6 of the brightest luma there (and at least 1/12 in the dark); a lone pixel or a line thinner
// than a pixel is moved by at most 3/4 toward its neighbour.
constexpr float kRelativeContrast = 1.0f / 6.0f;
constexpr float kMinContrast = 1.0f / 12.0f;
constexpr float kSubpixel = 0.75f;
// The search's steps along the edge, px: single pixels near, then longer (30 px in all).
constexpr float kSearchSteps[] = {1.0f, 1.0f, 1.0f, 1.0f, 1.5f, 2.0f, 2.0f, 4.0f, 8.0f, 8.0f};

// The area's lumas (Rec. 601 weights of the stored values, 0..1), clamped at its border as a
// texture would be.
struct LumaGrid {
  const float* luma;
  int width, height;
  float at(int u, int v) const {
    return luma[static_cast<std::size_t>(std::clamp(v, 0, height - 1)) * width + std::clamp(u, 0, width - 1)];
  }
};

bool inHoles(const std::vector<PixelRect>& holes, int x, int y) {
  for (const PixelRect& h : holes) {
    if (h.contains(x, y)) return true;
  }
  return false;
}

}  // namespace

void EdgeAntialias::apply(Image& frame, const std::vector<EdgeArea>& areas, const std::vector<std::uint8_t>& keep) {
  if (areas.empty()) return;
  m_source.width = frame.width;
  m_source.height = frame.height;
  m_source.rgba.assign(frame.rgba.begin(), frame.rgba.end());
  for (const EdgeArea& a : areas) applyArea(frame, a, keep);
}

void EdgeAntialias::applyArea(Image& frame, const EdgeArea& a, const std::vector<std::uint8_t>& keep) {
  const PixelRect r{std::max(a.area.x0, 0), std::max(a.area.y0, 0), std::min(a.area.x1, frame.width),
                    std::min(a.area.y1, frame.height)};
  if (r.empty()) return;
  const int aw = r.x1 - r.x0, ah = r.y1 - r.y0;
  m_luma.resize(static_cast<std::size_t>(aw) * ah);
  for (int v = 0; v < ah; ++v) {
    for (int u = 0; u < aw; ++u) {
      const std::uint8_t* p = m_source.pixel(r.x0 + u, r.y0 + v);
      m_luma[static_cast<std::size_t>(v) * aw + u] = (0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]) * (1.0f / 255.0f);
    }
  }
  const LumaGrid g{m_luma.data(), aw, ah};
  const bool has_keep = keep.size() == static_cast<std::size_t>(frame.width) * frame.height;
  for (int v = 0; v < ah; ++v) {
    for (int u = 0; u < aw; ++u) {
      // 1. The range over the pixel and its four neighbours; below the threshold, as drawn.
      const float m = g.at(u, v), n = g.at(u, v - 1), s = g.at(u, v + 1), e = g.at(u + 1, v), w = g.at(u - 1, v);
      const float lo = std::min({m, n, s, e, w}), hi = std::max({m, n, s, e, w});
      const float range = hi - lo;
      if (range < std::max(kMinContrast, hi * kRelativeContrast)) continue;
      const int x = r.x0 + u, y = r.y0 + v;
      if (has_keep && keep[static_cast<std::size_t>(y) * frame.width + x]) continue;
      if (inHoles(a.holes, x, y)) continue;
      const float nw = g.at(u - 1, v - 1), ne = g.at(u + 1, v - 1), sw = g.at(u - 1, v + 1), se = g.at(u + 1, v + 1);
      // 2. Which way the edge runs: an edge along x changes the luma between rows, so its second
      // differences down the three columns are the larger.
      const float across_rows = std::abs(nw + sw - 2 * w) + 2 * std::abs(n + s - 2 * m) + std::abs(ne + se - 2 * e);
      const float across_columns = std::abs(nw + ne - 2 * n) + 2 * std::abs(w + e - 2 * m) + std::abs(sw + se - 2 * s);
      const bool along_x = across_rows >= across_columns;
      // 3. Which side it lies on: the neighbour across it with the steeper change (-1 or +1).
      const float before = along_x ? n : w, after = along_x ? s : e;
      const bool toward_after = std::abs(after - m) >= std::abs(before - m);
      const int side = toward_after ? 1 : -1;
      const float beyond = toward_after ? after : before;
      const float gradient = std::max(std::abs(after - m), std::abs(before - m));
      // 4. The edge's two ends: along the line halfway to that neighbour (the average of the two
      // rows or columns there, linear between whole pixels), until the average departs from the
      // pixel's and its neighbour's by a quarter of the step across the edge.
      const auto across_at = [&](int k) {
        return along_x ? 0.5f * (g.at(u + k, v) + g.at(u + k, v + side)) : 0.5f * (g.at(u, v + k) + g.at(u + side, v + k));
      };
      const auto midline = [&](float t) {
        const float f = std::floor(t);
        const int i = static_cast<int>(f);
        const float frac = t - f;
        return frac == 0.0f ? across_at(i) : (1.0f - frac) * across_at(i) + frac * across_at(i + 1);
      };
      const float average = 0.5f * (m + beyond), quarter = 0.25f * gradient;
      float t_neg = 0, t_pos = 0, end_neg = 0, end_pos = 0;
      bool done_neg = false, done_pos = false;
      for (const float step : kSearchSteps) {
        if (done_neg && done_pos) break;
        if (!done_neg) {
          t_neg -= step;
          end_neg = midline(t_neg) - average;
          done_neg = std::abs(end_neg) >= quarter;
        }
        if (!done_pos) {
          t_pos += step;
          end_pos = midline(t_pos) - average;
          done_pos = std::abs(end_pos) >= quarter;
        }
      }
      // 5. On a straight edge between its ends the covered fraction falls off linearly from the
      // middle: 1/2 - (distance to the nearer end) / (length). It applies when the nearer end
      // turns toward the pixel's side (the end's luma departs the other way from the pixel's).
      const float d_neg = -t_neg, d_pos = t_pos;
      const float end = d_neg < d_pos ? end_neg : end_pos;
      const bool darker = m < average;
      float offset = (end < 0.0f) != darker ? 0.5f - std::min(d_neg, d_pos) / (d_neg + d_pos) : 0.0f;
      // 6. A lone pixel or a line thinner than a pixel: the 3x3 average's departure from the
      // pixel, smoothed, sets the offset instead if larger.
      const float blur = (2.0f * (n + s + e + w) + (nw + ne + sw + se)) / 12.0f;
      float f = std::clamp(std::abs(blur - m) / range, 0.0f, 1.0f);
      f = (3.0f - 2.0f * f) * f * f;
      offset = std::max(offset, kSubpixel * f * f);
      if (!(offset > 0.0f)) continue;
      // The pixel read `offset` of the way toward its neighbour across the edge.
      const int bx = along_x ? x : std::clamp(x + side, r.x0, r.x1 - 1);
      const int by = along_x ? std::clamp(y + side, r.y0, r.y1 - 1) : y;
      const std::uint8_t* c0 = m_source.pixel(x, y);
      const std::uint8_t* c1 = m_source.pixel(bx, by);
      std::uint8_t* out = frame.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        out[c] = static_cast<std::uint8_t>(std::lround((1.0f - offset) * c0[c] + offset * c1[c]));
      }
    }
  }
}

}  // namespace chutesim::render
