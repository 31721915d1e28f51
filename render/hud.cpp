#include "render/hud.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/vec.h"
#include "render/font_atlas.h"
#include "render/riser_curve.h"
#include "render/shader_program.h"

namespace chutesim::render {
namespace {

const char* kHudVertex = R"(#version 330 core
layout(location = 0) in vec2 a_pos;    // px, origin top-left of the view
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_view;                   // view size, px
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_pos.x / u_view.x * 2.0 - 1.0, 1.0 - a_pos.y / u_view.y * 2.0, 0.0, 1.0);
}
)";

const char* kHudFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;             // coverage in the red channel
out vec4 frag;
void main() { frag = vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r); }
)";

struct HudVertex {
  float x, y, u, v, r, g, b, a;
};

struct Rgba {
  float r, g, b, a;
};

// Where a HUD panel landed, px (view coordinates).
struct PanelExtent {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

constexpr Rgba kPanel{0.03f, 0.05f, 0.09f, 0.62f};
constexpr Rgba kText{0.96f, 0.97f, 1.0f, 1.0f};
constexpr Rgba kDim{0.70f, 0.75f, 0.82f, 1.0f};
constexpr Rgba kApexRed{1.0f, 0.07f, 0.05f, 1.0f};
constexpr Rgba kAmber{1.0f, 0.72f, 0.12f, 1.0f};
constexpr Rgba kGreen{0.25f, 0.85f, 0.35f, 1.0f};

// Collects the overlay's triangles: solid shapes use the atlas's covered corner.
class Painter {
 public:
  explicit Painter(FontAtlas& atlas) : m_atlas(atlas) {}
  std::vector<HudVertex>& vertices() { return m_v; }
  // The vertex count now, and a rectangle inserted there later (a panel sized after its text).
  std::size_t mark() const { return m_v.size(); }
  void insertRect(std::size_t at, float x, float y, float w, float h, Rgba c) {
    std::vector<HudVertex> tail(m_v.begin() + static_cast<std::ptrdiff_t>(at), m_v.end());
    m_v.resize(at);
    rect(x, y, w, h, c);
    m_v.insert(m_v.end(), tail.begin(), tail.end());
  }

  void triangle(float x0, float y0, float x1, float y1, float x2, float y2, Rgba c) {
    const float u = m_atlas.solidU(), v = m_atlas.solidV();
    m_v.push_back({x0, y0, u, v, c.r, c.g, c.b, c.a});
    m_v.push_back({x1, y1, u, v, c.r, c.g, c.b, c.a});
    m_v.push_back({x2, y2, u, v, c.r, c.g, c.b, c.a});
  }
  void rect(float x, float y, float w, float h, Rgba c) {
    triangle(x, y, x + w, y, x + w, y + h, c);
    triangle(x, y, x + w, y + h, x, y + h, c);
  }
  // A thick line segment as a quad.
  void line(float x0, float y0, float x1, float y1, float width, Rgba c) {
    const float dx = x1 - x0, dy = y1 - y0;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len <= 0) return;
    const float nx = -dy / len * 0.5f * width, ny = dx / len * 0.5f * width;
    triangle(x0 + nx, y0 + ny, x1 + nx, y1 + ny, x1 - nx, y1 - ny, c);
    triangle(x0 + nx, y0 + ny, x1 - nx, y1 - ny, x0 - nx, y0 - ny, c);
  }
  // An annulus sector between screen angles a0 and a1 (rad, counter-clockwise from +x, y up).
  void arc(float cx, float cy, float r_in, float r_out, double a0, double a1, Rgba c) {
    const int n = std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) / 0.05)));
    for (int i = 0; i < n; ++i) {
      const double t0 = a0 + (a1 - a0) * i / n, t1 = a0 + (a1 - a0) * (i + 1) / n;
      const auto px = [&](double r, double t) { return cx + static_cast<float>(r * std::cos(t)); };
      const auto py = [&](double r, double t) { return cy - static_cast<float>(r * std::sin(t)); };
      triangle(px(r_in, t0), py(r_in, t0), px(r_out, t0), py(r_out, t0), px(r_out, t1), py(r_out, t1), c);
      triangle(px(r_in, t0), py(r_in, t0), px(r_out, t1), py(r_out, t1), px(r_in, t1), py(r_in, t1), c);
    }
  }
  // Text with its baseline at y starting at x (pixel-snapped for crisp glyphs); returns its width.
  int text(FontStyle style, int size, float x, float y, const std::string& s, Rgba c) {
    int pen = static_cast<int>(std::lround(x));
    const int base = static_cast<int>(std::lround(y));
    for (char32_t cp : decodeUtf8(s)) {
      const Glyph& g = m_atlas.glyph(style, size, cp);
      if (g.width > 0 && g.height > 0) {
        const auto x0 = static_cast<float>(pen + g.left), y0 = static_cast<float>(base - g.top);
        const auto x1 = x0 + static_cast<float>(g.width), y1 = y0 + static_cast<float>(g.height);
        m_v.push_back({x0, y0, g.u0, g.v0, c.r, c.g, c.b, c.a});
        m_v.push_back({x1, y0, g.u1, g.v0, c.r, c.g, c.b, c.a});
        m_v.push_back({x1, y1, g.u1, g.v1, c.r, c.g, c.b, c.a});
        m_v.push_back({x0, y0, g.u0, g.v0, c.r, c.g, c.b, c.a});
        m_v.push_back({x1, y1, g.u1, g.v1, c.r, c.g, c.b, c.a});
        m_v.push_back({x0, y1, g.u0, g.v1, c.r, c.g, c.b, c.a});
      }
      pen += g.advance;
    }
    return pen - static_cast<int>(std::lround(x));
  }
  int width(FontStyle style, int size, const std::string& s) { return m_atlas.textWidth(style, size, s); }
  int ascender(FontStyle style, int size) { return m_atlas.ascender(style, size); }

 private:
  FontAtlas& m_atlas;
  std::vector<HudVertex> m_v;
};

std::string format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

// Phase names as words: "drogue_ride" -> "drogue ride".
std::string phaseText(const std::string& phase) {
  std::string s = phase.empty() ? "-" : phase;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

// Shortens `s` with an ellipsis until it fits `max_px`.
std::string fitted(Painter& p, FontStyle style, int size, std::string s, int max_px) {
  if (p.width(style, size, s) <= max_px) return s;
  while (!s.empty() && p.width(style, size, s + "\u2026") > max_px) {
    s.pop_back();
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xc0) == 0x80) s.pop_back();  // whole code points
    if (!s.empty() && static_cast<unsigned char>(s.back()) >= 0xc0) s.pop_back();
  }
  return s + "\u2026";
}

// `s` on at most two lines of `max_px`: broken at the last space that lets the first line fit, the
// second shortened with an ellipsis when it must be.
std::vector<std::string> wrapped(Painter& p, FontStyle style, int size, const std::string& s, int max_px) {
  if (p.width(style, size, s) <= max_px) return {s};
  for (std::size_t cut = s.rfind(' '); cut != std::string::npos && cut > 0; cut = s.rfind(' ', cut - 1)) {
    const std::string first = s.substr(0, cut);
    if (p.width(style, size, first) <= max_px) return {first, fitted(p, style, size, s.substr(cut + 1), max_px)};
  }
  return {fitted(p, style, size, s, max_px)};
}

// Top-left: the run and the state table (labels left, values right-aligned so digits stay put).
PanelExtent drawStatePanel(Painter& p, const Snapshot& s, const RunLabel& label, int size) {
  const float fs = static_cast<float>(size);
  const float pad = std::round(0.6f * fs);
  const float line = std::round(1.4f * fs);
  const float w = std::round(15.0f * fs);
  const int big = static_cast<int>(std::lround(1.2 * size));
  const std::size_t panel = p.mark();

  const float x0 = 2 * pad, x1 = pad + w - pad;
  const int inner = static_cast<int>(w - 2 * pad);
  float y = 2 * pad + static_cast<float>(p.ascender(FontStyle::kBold, big));
  p.text(FontStyle::kBold, big, x0, y, fitted(p, FontStyle::kBold, big, label.strategy.empty() ? "-" : label.strategy, inner),
         kAmber);
  y += std::round(1.3f * static_cast<float>(big));
  if (!label.title.empty()) {
    for (const std::string& part : wrapped(p, FontStyle::kRegular, size, label.title, inner)) {
      p.text(FontStyle::kRegular, size, x0, y, part, kDim);
      y += line;
    }
  }
  const auto row = [&](const std::string& name, const std::string& value) {
    p.text(FontStyle::kRegular, size, x0, y, name, kDim);
    p.text(FontStyle::kBold, size, x1 - static_cast<float>(p.width(FontStyle::kBold, size, value)), y, value, kText);
    y += line;
  };
  if (!label.case_text.empty()) row("case", label.case_text);
  row("time", format("%.2f s", s.t_s));
  row("phase", phaseText(s.phase));
  row("altitude", format("%.0f m", s.altitude_m));
  row("airspeed", format("%.1f m/s", s.airspeed_mps));
  char rates[96];
  std::snprintf(rates, sizeof rates, "%+.1f  %+.1f  %+.1f", s.rates_dps.x(), s.rates_dps.y(), s.rates_dps.z());
  // The label, then the values right-aligned: on the same line when both fit with a gap, else below.
  const std::string rates_label = "p q r \u00b0/s";
  p.text(FontStyle::kRegular, size, x0, y, rates_label, kDim);
  const int rates_w = p.width(FontStyle::kBold, size, rates);
  if (p.width(FontStyle::kRegular, size, rates_label) + size + rates_w > inner) y += line;
  p.text(FontStyle::kBold, size, x1 - static_cast<float>(rates_w), y, rates, kText);
  y += line;
  const float bottom = y - line + 0.45f * fs + pad;
  p.insertRect(panel, pad, pad, w, bottom - pad, kPanel);
  return PanelExtent{pad, pad, pad + w, bottom};
}

// Top-right: total AoA on a half dial, 0 deg on the left, 180 deg (heat shield forward) on the right.
// The green band: the vehicle's heat-shield-forward attitudes between its hang under the drogues and
// its free-flight trim (RunLabel), none when they are not known.
PanelExtent drawAoaDial(Painter& p, const Snapshot& s, double band_low_deg, double band_high_deg, int view_w, int size) {
  const float pad = std::round(0.6f * static_cast<float>(size));
  const float r = std::round(4.2f * static_cast<float>(size));
  const float w = 2 * r + 3 * pad, h = r + 5.0f * static_cast<float>(size);
  const float left = static_cast<float>(view_w) - pad - w;
  p.rect(left, pad, w, h, kPanel);
  const float cx = left + w * 0.5f;
  const float title_y = pad + pad + static_cast<float>(p.ascender(FontStyle::kRegular, size));
  const std::string title = "total AoA";
  p.text(FontStyle::kRegular, size, cx - 0.5f * static_cast<float>(p.width(FontStyle::kRegular, size, title)), title_y,
         title, kDim);
  const float cy = title_y + 0.6f * static_cast<float>(size) + r;
  const auto screenAngle = [](double alpha_deg) { return kPi - std::clamp(alpha_deg, 0.0, 180.0) * kDegToRad; };
  const float r_in = r * 0.80f;
  p.arc(cx, cy, r_in, r, screenAngle(0), screenAngle(90), Rgba{0.80f, 0.14f, 0.10f, 0.95f});
  p.arc(cx, cy, r_in, r, screenAngle(90), screenAngle(180), Rgba{0.45f, 0.48f, 0.52f, 0.95f});
  if (std::isfinite(band_low_deg) && std::isfinite(band_high_deg) && band_high_deg > band_low_deg) {
    p.arc(cx, cy, r_in * 0.92f, r * 1.04f, screenAngle(band_low_deg), screenAngle(band_high_deg),
          Rgba{0.20f, 0.80f, 0.32f, 1.0f});
  }
  // Ticks every 30 deg; 90 deg long and labelled.
  for (int a = 0; a <= 180; a += 30) {
    const double t = screenAngle(a);
    const float inner = a == 90 ? r * 0.62f : r * 0.74f;
    const float c = static_cast<float>(std::cos(t)), sn = static_cast<float>(std::sin(t));
    p.line(cx + inner * c, cy - inner * sn, cx + r * 1.06f * c, cy - r * 1.06f * sn, a == 90 ? 3.0f : 1.5f, kText);
  }
  const int small = std::max(10, static_cast<int>(std::lround(0.8 * size)));
  p.text(FontStyle::kBold, small, cx - 0.5f * static_cast<float>(p.width(FontStyle::kBold, small, "90")),
         cy - r * 0.62f + static_cast<float>(p.ascender(FontStyle::kBold, small)) + 1.0f, "90", kText);
  const float label_y = cy + static_cast<float>(p.ascender(FontStyle::kRegular, small)) + 2.0f;
  p.text(FontStyle::kRegular, small, cx - r, label_y, "0", kDim);
  p.text(FontStyle::kRegular, small, cx + r - static_cast<float>(p.width(FontStyle::kRegular, small, "180")), label_y,
         "180", kDim);
  // Needle and hub.
  const double t = screenAngle(s.alpha_total_deg);
  const float c = static_cast<float>(std::cos(t)), sn = static_cast<float>(std::sin(t));
  const bool apex_forward = s.alpha_total_deg < 90;
  const Rgba needle = apex_forward ? kApexRed : kText;
  p.line(cx, cy, cx + r * 0.97f * c, cy - r * 0.97f * sn, std::max(2.5f, 0.18f * static_cast<float>(size)), needle);
  p.arc(cx, cy, 0, 0.12f * r, 0, 2 * kPi, needle);
  // The number.
  const int big = static_cast<int>(std::lround(1.3 * size));
  const std::string value = format("%.1f\u00b0", s.alpha_total_deg);
  const float value_y = label_y + 0.35f * static_cast<float>(size) + static_cast<float>(p.ascender(FontStyle::kBold, big));
  p.text(FontStyle::kBold, big, cx - 0.5f * static_cast<float>(p.width(FontStyle::kBold, big, value)), value_y, value,
         apex_forward ? kApexRed : kText);
  return PanelExtent{left, pad, left + w, pad + h};
}

// Bottom-right: what the risers' colours mean: tension from 0 to the full-scale red, slack, and
// contact with the capsule.
void drawRiserLegend(Painter& p, double full_scale_N, int view_w, int view_h, int size) {
  const float fs = static_cast<float>(size);
  const float pad = std::round(0.6f * fs);
  const int small = std::max(5, static_cast<int>(std::lround(0.85 * size)));
  const float bar_w = std::round(8.0f * fs), bar_h = std::round(0.6f * fs);
  const std::string full = format("%.0f kN", full_scale_N / 1e3);
  const float w = bar_w + 2 * pad, h = std::round(5.0f * fs);
  const float left = static_cast<float>(view_w) - pad - w, top = static_cast<float>(view_h) - pad - h;
  p.rect(left, top, w, h, kPanel);
  const float x = left + pad;
  float y = top + pad + static_cast<float>(p.ascender(FontStyle::kRegular, small));
  p.text(FontStyle::kRegular, small, x, y, "riser tension", kDim);
  y += 0.5f * fs;
  constexpr int kSteps = 24;
  for (int i = 0; i < kSteps; ++i) {
    const Vec3 c = riserTensionColor(full_scale_N * (i + 0.5) / kSteps, full_scale_N);
    p.rect(x + bar_w * static_cast<float>(i) / kSteps, y, bar_w / kSteps + 0.5f, bar_h,
           Rgba{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()), 1.0f});
  }
  y += bar_h + static_cast<float>(p.ascender(FontStyle::kRegular, small)) + 0.2f * fs;
  p.text(FontStyle::kRegular, small, x, y, "0", kDim);
  p.text(FontStyle::kRegular, small, x + bar_w - static_cast<float>(p.width(FontStyle::kRegular, small, full)), y, full, kDim);
  y += 0.3f * fs;
  const auto swatch = [&](float sx, const Vec3& c, const std::string& text) {
    p.rect(sx, y, bar_h, bar_h, Rgba{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()), 1.0f});
    p.text(FontStyle::kRegular, small, sx + bar_h + 0.3f * fs, y + bar_h, text, kDim);
  };
  swatch(x, slackRiserColor(), "slack");
  swatch(x + 0.5f * bar_w, riserContactColor(), "contact");
}

// Bottom-left: the release window and the release, as coloured chips.
void drawReleaseChips(Painter& p, const Snapshot& s, const RunLabel& label, int view_h, int size) {
  const float pad = std::round(0.6f * static_cast<float>(size));
  const float chip_h = std::round(1.7f * static_cast<float>(size));
  float y = static_cast<float>(view_h) - pad - chip_h;
  const auto chip = [&](const std::string& text, Rgba fill, Rgba ink, FontStyle style) {
    const float w = static_cast<float>(p.width(style, size, text)) + 2 * pad;
    p.rect(pad, y, w, chip_h, fill);
    const float base = y + 0.5f * chip_h + 0.36f * static_cast<float>(size);
    p.text(style, size, 2 * pad, base, text, ink);
    y -= chip_h + 0.4f * pad;
  };
  const double t = s.t_s;
  // Riser contact (issue 7): the zones of the capsule a riser has pressed on so far.
  if (!s.contact_zones.empty()) {
    std::string zones;
    for (const std::string& z : s.contact_zones) {
      std::string name = z;
      std::replace(name.begin(), name.end(), '_', ' ');
      zones += (zones.empty() ? "" : ", ") + name;
    }
    chip("RISER CONTACT  " + zones, Rgba{0.80f, 0.05f, 0.05f, 0.92f}, kText, FontStyle::kBold);
  }
  const bool released = label.release_time_s >= 0 && t >= label.release_time_s;
  if (released) chip(format("RELEASE  %.2f s", label.release_time_s), Rgba{0.10f, 0.55f, 0.22f, 0.90f}, kText, FontStyle::kBold);
  if (label.window_open_time_s >= 0) {
    const bool open = t >= label.window_open_time_s && (label.window_close_time_s < 0 || t < label.window_close_time_s);
    if (open) {
      chip("WINDOW OPEN", Rgba{0.95f, 0.68f, 0.10f, 0.92f}, Rgba{0.05f, 0.05f, 0.05f, 1.0f}, FontStyle::kBold);
    } else if (t < label.window_open_time_s) {
      chip(format("window opens %.1f s", label.window_open_time_s), kPanel, kDim, FontStyle::kRegular);
    } else {
      chip(format("window closed %.1f s", label.window_close_time_s), kPanel, kDim, FontStyle::kRegular);
    }
  }
}

// The warning, centred between the two top panels (shrunk to fit there), or centred below them
// when the view is too narrow; on a dark plate so it reads over sea and sky alike.
void drawApexForward(Painter& p, int view_w, const PanelExtent& left, const PanelExtent& right, int size) {
  const std::string text = "APEX FORWARD";
  const float gap = std::round(0.6f * static_cast<float>(size));
  const float free_w = right.x0 - left.x1 - 2 * gap;
  int big = static_cast<int>(std::lround(2.4 * size));
  const int min_big = static_cast<int>(std::lround(1.5 * size));
  const auto plateWidth = [&](int s) { return static_cast<float>(p.width(FontStyle::kBold, s, text) + s); };
  while (big > min_big && plateWidth(big) > free_w) --big;
  const bool between = plateWidth(big) <= free_w;
  if (!between) big = static_cast<int>(std::lround(2.0 * size));
  const float w = static_cast<float>(p.width(FontStyle::kBold, big, text));
  const float fb = static_cast<float>(big);
  const float asc = static_cast<float>(p.ascender(FontStyle::kBold, big));
  const float x = between ? std::round(left.x1 + gap + 0.5f * (free_w - w)) : std::round(0.5f * (static_cast<float>(view_w) - w));
  const float top = between ? gap : std::max(left.y1, right.y1) + gap;
  const float base = std::round(top + 0.2f * fb + asc);
  p.rect(x - 0.5f * fb, top, w + fb, asc + 0.55f * fb, Rgba{0.0f, 0.0f, 0.0f, 0.55f});
  p.text(FontStyle::kBold, big, x, base, text, kApexRed);
}

}  // namespace

struct Hud::Impl {
  FontAtlas atlas;
  ShaderProgram program;
  GLuint vao = 0, vbo = 0, texture = 0;

  Impl(const std::string& font, const std::string& bold)
      : atlas(font, bold), program("hud", kHudVertex, kHudFragment) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const auto stride = static_cast<GLsizei>(sizeof(HudVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(HudVertex, x)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(HudVertex, u)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(HudVertex, r)));
    glBindVertexArray(0);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, FontAtlas::kSize, FontAtlas::kSize, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
  }
  ~Impl() {
    glDeleteTextures(1, &texture);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }
};

Hud::Hud(const std::string& font_path, const std::string& bold_font_path)
    : m_impl(std::make_unique<Impl>(font_path, bold_font_path)) {}

Hud::~Hud() = default;

int Hud::textSize(int view_width, int view_height) {
  const double basis = std::min(static_cast<double>(view_height), 0.9 * view_width);
  // Scaled with the frame down to 6 px, so that a small frame (320x180) keeps the capsule in view.
  return std::clamp(static_cast<int>(std::lround(basis / 38.0)), 6, 40);
}

void Hud::draw(const Snapshot& snapshot, const RunLabel& label, int view_width, int view_height,
               std::vector<PixelRect>* covered) {
  const int size = textSize(view_width, view_height);
  Painter painter(m_impl->atlas);
  const PanelExtent state = drawStatePanel(painter, snapshot, label, size);
  drawRiserLegend(painter, label.tension_full_scale_N, view_width, view_height, size);
  const PanelExtent dial = drawAoaDial(painter, snapshot, label.trim_band_low_deg, label.trim_band_high_deg, view_width, size);
  drawReleaseChips(painter, snapshot, label, view_height, size);
  if (snapshot.alpha_total_deg < 90) drawApexForward(painter, view_width, state, dial, size);

  glBindTexture(GL_TEXTURE_2D, m_impl->texture);
  if (m_impl->atlas.dirty()) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, FontAtlas::kSize, FontAtlas::kSize, GL_RED, GL_UNSIGNED_BYTE,
                    m_impl->atlas.pixels().data());
    m_impl->atlas.clearDirty();
  }
  const auto& v = painter.vertices();
  if (covered != nullptr) {
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
      const float xa = std::min({v[i].x, v[i + 1].x, v[i + 2].x}), xb = std::max({v[i].x, v[i + 1].x, v[i + 2].x});
      const float ya = std::min({v[i].y, v[i + 1].y, v[i + 2].y}), yb = std::max({v[i].y, v[i + 1].y, v[i + 2].y});
      covered->push_back(PixelRect{static_cast<int>(std::floor(xa)), static_cast<int>(std::floor(ya)),
                                   static_cast<int>(std::ceil(xb)), static_cast<int>(std::ceil(yb))});
    }
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  m_impl->program.use();
  m_impl->program.setVec2("u_view", static_cast<float>(view_width), static_cast<float>(view_height));
  m_impl->program.setInt("u_atlas", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(m_impl->vao);
  glBindBuffer(GL_ARRAY_BUFFER, m_impl->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(HudVertex)), v.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  glBindVertexArray(0);
  glDisable(GL_BLEND);
}

}  // namespace chutesim::render
