#include "render/scene_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <vector>

#include "render/canopy_mesh.h"
#include "render/canopy_pose.h"
#include "render/capsule_mesh.h"
#include "render/riser_curve.h"
#include "render/shader_program.h"

namespace chutesim::render {
namespace {

// ---- shaders ---------------------------------------------------------------------------------

// Sky and sea for every pixel from its view ray: sky gradient with a sun glow; below the horizon
// the sea plane z = 0, with sine-sum wave normals (faded where a pixel covers a wavelength), a
// Fresnel sky reflection, the sun's glint, and haze toward the horizon.
const char* kBackgroundVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // one triangle over the view
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* kBackgroundFragment = R"(#version 330 core
uniform vec4 u_viewport;     // GL x, y, width, height of the view, px
uniform vec3 u_right;        // camera basis scaled by tan(fov/2) (and the aspect for right)
uniform vec3 u_up;
uniform vec3 u_forward;
uniform float u_eye_z;       // eye height above the sea, m
uniform vec2 u_eye_xy;       // eye east/north modulo the waves' common period, m
uniform float u_pixel_angle; // rad per pixel, vertically
uniform vec4 u_wave_phase;   // time-dependent phase of each wave, rad
uniform vec3 u_sun;          // unit, toward the sun
out vec4 frag;

const vec3 kZenith = vec3(0.13, 0.33, 0.70);
const vec3 kHorizon = vec3(0.74, 0.83, 0.92);
const vec3 kDeep = vec3(0.025, 0.12, 0.21);
const vec3 kSunColor = vec3(1.0, 0.96, 0.88);
const float kTwoPiOverPeriod = 6.2831853 / 1000.0;

// Powers by squaring: llvmpipe runs this for every pixel, and pow() is costly there.
float pow16(float x) { x *= x; x *= x; x *= x; return x * x; }

vec3 sky(vec3 d) {
  vec3 c = mix(kHorizon, kZenith, sqrt(max(d.z, 0.0)));
  float s = max(dot(d, u_sun), 0.0);
  c += kSunColor * (0.18 * pow16(s) + 0.6 * smoothstep(0.9990, 0.9996, s));
  return c;
}

// One wave's slope contribution: integer wave numbers per 1000 m, so u_eye_xy may be wrapped.
vec2 wave(vec2 n, float phase, vec2 p, float footprint) {
  vec2 k = n * kTwoPiOverPeriod;
  float wavelength = 1000.0 / length(n);
  float fade = clamp(1.0 - 8.0 * footprint / wavelength, 0.0, 1.0);
  return k * (0.008 * wavelength * fade * cos(dot(k, p) + phase));
}

void main() {
  vec2 ndc = (gl_FragCoord.xy - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0;
  vec3 d = normalize(u_forward + ndc.x * u_right + ndc.y * u_up);
  if (d.z >= 0.0 || u_eye_z <= 0.0) {
    frag = vec4(sky(d), 1.0);
    return;
  }
  float t = u_eye_z / -d.z;
  vec2 p = u_eye_xy + d.xy * t;
  float footprint = t * u_pixel_angle / max(-d.z, 0.02);
  vec2 slope = wave(vec2(7.0, 3.0), u_wave_phase.x, p, footprint) + wave(vec2(-5.0, 12.0), u_wave_phase.y, p, footprint) +
               wave(vec2(23.0, -17.0), u_wave_phase.z, p, footprint);
  vec3 n = normalize(vec3(-slope, 1.0));
  vec3 r = reflect(d, n);
  r.z = abs(r.z);
  float m = 1.0 - max(dot(-d, n), 0.0);
  float m2 = m * m;
  float fresnel = 0.02 + 0.98 * m2 * m2 * m;
  vec3 water = kDeep * (0.75 + 0.5 * max(dot(n, u_sun), 0.0));
  vec3 c = mix(water, sky(r), fresnel);
  float g = pow16(max(dot(r, u_sun), 0.0));
  c += kSunColor * 0.30 * g * g * g * g;  // the sun's glint
  float haze = 1.0 - exp(-t / 14000.0);
  frag = vec4(mix(c, kHorizon, haze), 1.0);
}
)";

// The background drawn at half resolution, stretched over the view with bilinear filtering: the
// sky and the sea vary slowly across pixels, and at full resolution this pass was a third of a
// 1280x720 frame under llvmpipe (measured: 10.7 of 31.4 ms with 4x MSAA).
const char* kStretchFragment = R"(#version 330 core
uniform sampler2D u_image;
uniform vec4 u_viewport;     // GL x, y, width, height of the view, px
out vec4 frag;
void main() {
  frag = vec4(texture(u_image, (gl_FragCoord.xy - u_viewport.xy) / u_viewport.zw).rgb, 1.0);
}
)";

const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in float a_emission;
uniform mat4 u_model;        // model -> eye-relative world
uniform mat3 u_normal;       // inverse transpose of u_model's 3x3
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;
out float v_emission;
void main() {
  v_emission = a_emission;
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = u_normal * a_normal;
  v_color = a_color;
  gl_Position = u_view_proj * w;
}
)";

// Sun (Lambert + Blinn-Phong) and a sky/sea hemisphere ambient. Canopies (u_mode 1) take their
// colour from the gore parity and let some sun through the fabric; bags (2) use u_color_a.
const char* kLitFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
in float v_emission;
uniform vec3 u_sun;
uniform int u_mode;
uniform vec3 u_color_a;
uniform vec3 u_color_b;
uniform float u_specular;
uniform float u_shininess;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 albedo = u_mode == 1 ? mix(u_color_a, u_color_b, v_color.r) : (u_mode == 2 ? u_color_a : v_color);
  vec3 v = normalize(-v_world);
  // Canopy fabric is thin: sunlight on either side lights it (wrap-around through the cloth).
  float diffuse = u_mode == 1 ? max(dot(n, u_sun), 0.0) + 0.55 * max(-dot(n, u_sun), 0.0) : max(dot(n, u_sun), 0.0);
  vec3 ambient = mix(vec3(0.16, 0.20, 0.25), vec3(0.50, 0.56, 0.66), 0.5 + 0.5 * n.z);
  // Key light (sun), a fill light from the eye so faces toward the camera always read, and ambient.
  float fill = 0.35 * max(dot(n, v), 0.0);
  vec3 c = albedo * (0.7 * ambient + 0.9 * vec3(1.0, 0.97, 0.90) * diffuse + vec3(fill));
  if (u_mode == 1) c += albedo * 0.15;  // light scattered inside the canopy
  float spec = diffuse > 0.0 ? pow(max(dot(n, normalize(u_sun + v)), 0.0), u_shininess) : 0.0;
  c += vec3(u_specular * spec) + v_emission * albedo;
  frag = vec4(c / max(1.0, max(c.r, max(c.g, c.b))), 1.0);  // over-bright keeps its hue
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;   // eye-relative world, m
layout(location = 1) in vec3 a_color;
uniform mat4 u_view_proj;
out vec3 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

const char* kLineFragment = R"(#version 330 core
in vec3 v_color;
out vec4 frag;
void main() { frag = vec4(v_color, 1.0); }
)";

// ---- helpers ---------------------------------------------------------------------------------

struct LineVertex {
  float position[3];
  float color[3];
};

struct StaticMesh {
  GLuint vao = 0, vbo = 0;
  GLsizei count = 0;
};

StaticMesh upload(const std::vector<LitVertex>& vertices) {
  StaticMesh m;
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(LitVertex)), vertices.data(),
               GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(LitVertex));
  for (GLuint i = 0; i < 3; ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(i * 3 * sizeof(float)));
  }
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(LitVertex, emission)));
  glBindVertexArray(0);
  m.count = static_cast<GLsizei>(vertices.size());
  return m;
}

void release(StaticMesh& m) {
  glDeleteBuffers(1, &m.vbo);
  glDeleteVertexArrays(1, &m.vao);
}

void toFloat(const Eigen::Matrix4d& m, float* out) {
  const Eigen::Matrix4f f = m.cast<float>();
  std::copy(f.data(), f.data() + 16, out);
}

// Rigid placement and scale as a 4x4: world = t + r * diag(s) * model.
Eigen::Matrix4d modelMatrix(const Vec3& t, const Mat3& r, const Vec3& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = r * s.asDiagonal();
  m.block<3, 1>(0, 3) = t;
  return m;
}

// A rotation whose z column is `axis` (unit); x and y chosen from the world so gores stay put.
Mat3 frameAlong(const Vec3& axis) {
  Vec3 x = Vec3::UnitX().cross(axis);
  if (x.norm() < 0.1) x = Vec3::UnitY().cross(axis);
  x.normalize();
  Mat3 r;
  r.col(0) = x;
  r.col(1) = axis.cross(x);
  r.col(2) = axis;
  return r;
}

const Vec3 kSunDirection = [] {
  const double az = 140 * kDegToRad, el = 38 * kDegToRad;  // from the south-east, high afternoon
  return Vec3(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
}();

struct CanopyLook {
  int gores;
  Vec3 color_a, color_b;
};

CanopyLook canopyLook(CanopyKind kind) {
  const Vec3 white(0.93, 0.93, 0.91), orange(0.96, 0.42, 0.07);
  switch (kind) {
    case CanopyKind::kDrogue:
      return {16, white, orange};
    case CanopyKind::kMainPilot:
      return {12, white, orange};
    case CanopyKind::kMain:
      return {24, orange, white};
  }
  return {16, white, orange};
}

}  // namespace

struct SceneRenderer::Impl {
  ShaderProgram background{"background", kBackgroundVertex, kBackgroundFragment};
  ShaderProgram stretch{"stretch", kBackgroundVertex, kStretchFragment};
  GLuint bg_fbo = 0, bg_texture = 0;  // the half-resolution background target
  int bg_width = 0, bg_height = 0;
  ShaderProgram lit{"lit", kLitVertex, kLitFragment};
  ShaderProgram line{"line", kLineVertex, kLineFragment};
  StaticMesh capsule, box;
  StaticMesh domes[3];  // by CanopyKind
  GLuint empty_vao = 0;
  GLuint line_vao = 0, line_vbo = 0;
  std::vector<LineVertex> lines;  // this view's ribbons, rebuilt each draw

  explicit Impl(const MeshAsset& mesh) {
    capsule = upload(buildCapsuleVertices(mesh));
    box = upload(buildUnitBox());
    for (CanopyKind k : {CanopyKind::kDrogue, CanopyKind::kMainPilot, CanopyKind::kMain}) {
      domes[static_cast<int>(k)] = upload(buildCanopyDome(canopyLook(k).gores));
    }
    glGenVertexArrays(1, &empty_vao);
    glGenVertexArrays(1, &line_vao);
    glGenBuffers(1, &line_vbo);
    glBindVertexArray(line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
    const auto stride = static_cast<GLsizei>(sizeof(LineVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
  }
  ~Impl() {
    release(capsule);
    release(box);
    for (auto& d : domes) release(d);
    glDeleteVertexArrays(1, &empty_vao);
    glDeleteBuffers(1, &line_vbo);
    glDeleteVertexArrays(1, &line_vao);
    if (bg_fbo) glDeleteFramebuffers(1, &bg_fbo);
    if (bg_texture) glDeleteTextures(1, &bg_texture);
  }

  // The background target for a view of w x h px, (re)made when the size changes.
  void backgroundTarget(int w, int h) {
    if (bg_fbo && w == bg_width && h == bg_height) return;
    if (bg_fbo) glDeleteFramebuffers(1, &bg_fbo);
    if (bg_texture) glDeleteTextures(1, &bg_texture);
    bg_width = w;
    bg_height = h;
    glGenTextures(1, &bg_texture);
    glBindTexture(GL_TEXTURE_2D, bg_texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenFramebuffers(1, &bg_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, bg_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, bg_texture, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("render: the background framebuffer is incomplete");
    }
  }

  // Appends a camera-facing ribbon `width_px` wide along eye-relative points `p`.
  void ribbon(const std::vector<Vec3>& p, const Vec3& color, double width_px, double pixel_angle) {
    if (p.size() < 2) return;
    std::vector<Vec3> side(p.size(), Vec3::Zero());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 tangent = p[std::min(i + 1, p.size() - 1)] - p[i > 0 ? i - 1 : 0];
      const Vec3 s = tangent.cross(p[i]);
      const double n = s.norm();
      if (n > 1e-12) side[i] = s / n * (0.5 * width_px * pixel_angle * p[i].norm());
    }
    const float c[3] = {static_cast<float>(color.x()), static_cast<float>(color.y()), static_cast<float>(color.z())};
    const auto vert = [&](const Vec3& q) {
      return LineVertex{{static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())},
                        {c[0], c[1], c[2]}};
    };
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const LineVertex a = vert(p[i] - side[i]), b = vert(p[i] + side[i]), d = vert(p[i + 1] + side[i + 1]),
                       e = vert(p[i + 1] - side[i + 1]);
      lines.insert(lines.end(), {a, b, d, a, d, e});
    }
  }

  void drawLit(const StaticMesh& mesh, const Eigen::Matrix4d& model) {
    float m[16];
    toFloat(model, m);
    const Eigen::Matrix3f normal = model.block<3, 3>(0, 0).inverse().transpose().cast<float>();
    lit.setMat4("u_model", m);
    lit.setMat3("u_normal", normal.data());
    glBindVertexArray(mesh.vao);
    glDrawArrays(GL_TRIANGLES, 0, mesh.count);
  }
};

SceneRenderer::SceneRenderer(const MeshAsset& capsule) : m_impl(std::make_unique<Impl>(capsule)) {}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::draw(const Snapshot& snapshot, const CameraPose& camera, int gl_x, int gl_y, int view_width,
                         int view_height, double tension_full_scale_N, const SceneParts& parts) {
  Impl& im = *m_impl;
  const Vec3 eye = camera.eye_m;
  const Eigen::Matrix4d view = viewRotation(camera);
  float view_proj[16];
  toFloat(projection(camera) * view, view_proj);
  const float sun[3] = {static_cast<float>(kSunDirection.x()), static_cast<float>(kSunDirection.y()),
                        static_cast<float>(kSunDirection.z())};
  const double tan_half = std::tan(0.5 * camera.fov_y_rad);
  const double pixel_angle = 2.0 * tan_half / std::max(1, view_height);

  // Background: sky and sea by ray, at half resolution into its own target, then stretched over the
  // view in the frame's framebuffer (whatever the caller bound: the MSAA target or the OSMesa buffer).
  GLint frame_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &frame_fbo);
  const int bg_w = std::max(1, (view_width + 1) / 2), bg_h = std::max(1, (view_height + 1) / 2);
  im.backgroundTarget(bg_w, bg_h);
  glBindFramebuffer(GL_FRAMEBUFFER, im.bg_fbo);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, bg_w, bg_h);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  im.background.use();
  {
    const Vec3 right = view.block<1, 3>(0, 0).transpose() * (tan_half * camera.aspect);
    const Vec3 up = view.block<1, 3>(1, 0).transpose() * tan_half;
    const Vec3 forward = -view.block<1, 3>(2, 0).transpose();
    im.background.setVec3("u_right", static_cast<float>(right.x()), static_cast<float>(right.y()),
                          static_cast<float>(right.z()));
    im.background.setVec3("u_up", static_cast<float>(up.x()), static_cast<float>(up.y()), static_cast<float>(up.z()));
    im.background.setVec3("u_forward", static_cast<float>(forward.x()), static_cast<float>(forward.y()),
                          static_cast<float>(forward.z()));
    im.background.setVec4("u_viewport", 0.0f, 0.0f, static_cast<float>(bg_w), static_cast<float>(bg_h));
    constexpr double kPeriod = 1000.0;  // m, common period of the waves (shader's kWaveK)
    const auto wrap = [&](double v) { return v - kPeriod * std::floor(v / kPeriod); };
    im.background.setVec2("u_eye_xy", static_cast<float>(wrap(eye.x())), static_cast<float>(wrap(eye.y())));
    im.background.setFloat("u_eye_z", static_cast<float>(eye.z()));
    im.background.setFloat("u_pixel_angle", static_cast<float>(2.0 * tan_half / bg_h));
    im.background.setVec3("u_sun", sun);
    // Deep-water waves travel: phase = -omega t, omega = sqrt(g k), wrapped in double.
    const double kx[4][2] = {{7, 3}, {-5, 12}, {23, -17}, {41, 44}};
    float phase[4];
    for (int i = 0; i < 4; ++i) {
      const double k = 2.0 * kPi / kPeriod * std::hypot(kx[i][0], kx[i][1]);
      const double ph = -std::sqrt(kStandardGravity * k) * snapshot.t_s;
      phase[i] = static_cast<float>(ph - 2.0 * kPi * std::floor(ph / (2.0 * kPi)));
    }
    im.background.setVec4("u_wave_phase", phase[0], phase[1], phase[2], phase[3]);
  }
  glBindVertexArray(im.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(frame_fbo));
  glViewport(gl_x, gl_y, view_width, view_height);
  glScissor(gl_x, gl_y, view_width, view_height);
  glEnable(GL_SCISSOR_TEST);
  im.stretch.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, im.bg_texture);
  im.stretch.setInt("u_image", 0);
  im.stretch.setVec4("u_viewport", static_cast<float>(gl_x), static_cast<float>(gl_y), static_cast<float>(view_width),
                     static_cast<float>(view_height));
  glDrawArrays(GL_TRIANGLES, 0, 3);

  // Bodies: depth-tested; the capsule is closed (back faces culled), domes are open (not culled).
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  im.lit.use();
  im.lit.setMat4("u_view_proj", view_proj);
  im.lit.setVec3("u_sun", sun);

  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  im.lit.setInt("u_mode", 0);
  im.lit.setFloat("u_specular", 0.35f);
  im.lit.setFloat("u_shininess", 40.0f);
  const Mat3 attitude = snapshot.capsule_attitude.normalized().toRotationMatrix();
  Eigen::Matrix4d capsule_model = modelMatrix(snapshot.capsule_position_m - eye, attitude, Vec3::Ones());
  capsule_model.block<3, 1>(0, 3) -= attitude * snapshot.capsule_cg_body_m;
  if (parts.capsule) im.drawLit(im.capsule, capsule_model);

  im.lines.clear();
  const double line_px = std::max(1.0, view_height / 600.0);
  const double riser_px = std::max(2.0, view_height / 240.0);
  for (const auto& canopy : snapshot.canopies) {
    const CanopyPose pose = canopyPose(canopy, snapshot);
    if (!pose.visible || !parts.canopies) continue;
    const CanopyLook look = canopyLook(canopy.kind);
    const Mat3 frame = frameAlong(pose.axis);
    if (pose.packed) {
      glEnable(GL_CULL_FACE);
      im.lit.setInt("u_mode", 2);
      im.lit.setVec3("u_color_a", 0.82f, 0.76f, 0.62f);
      im.lit.setFloat("u_specular", 0.05f);
      im.lit.setFloat("u_shininess", 8.0f);
      im.drawLit(im.box, modelMatrix(pose.skirt_centre_m - eye, frame,
                                     Vec3(pose.bag_size_m, pose.bag_size_m, 1.4 * pose.bag_size_m)));
      continue;
    }
    glDisable(GL_CULL_FACE);
    im.lit.setInt("u_mode", 1);
    im.lit.setVec3("u_color_a", static_cast<float>(look.color_a.x()), static_cast<float>(look.color_a.y()),
                   static_cast<float>(look.color_a.z()));
    im.lit.setVec3("u_color_b", static_cast<float>(look.color_b.x()), static_cast<float>(look.color_b.y()),
                   static_cast<float>(look.color_b.z()));
    im.lit.setFloat("u_specular", 0.08f);
    im.lit.setFloat("u_shininess", 12.0f);
    im.drawLit(im.domes[static_cast<int>(canopy.kind)],
               modelMatrix(pose.skirt_centre_m - eye, frame, Vec3(pose.radius_m, pose.radius_m, pose.height_m)));
    // Suspension lines from every seam at the skirt to the confluence.
    for (int k = 0; k < look.gores; ++k) {
      float x = 0, y = 0;
      domeSkirtPoint(look.gores, k, x, y);
      const Vec3 skirt = pose.skirt_centre_m + frame * Vec3(x * pose.radius_m, y * pose.radius_m, 0.0);
      im.ribbon({pose.confluence_m - eye, skirt - eye}, Vec3(0.85, 0.85, 0.82), line_px, pixel_angle);
    }
  }
  for (const auto& riser : snapshot.risers) {
    if (!riser.active || !parts.risers) continue;
    // A bridle's legs: straight from their anchors to the confluence, in the riser's colour (the
    // legs' own tensions are not recorded).
    for (const Vec3& anchor : riser.leg_anchors_m) {
      const Vec3 colour = riser.taut ? riserTensionColor(riser.tension_N, tension_full_scale_N) : slackRiserColor();
      im.ribbon({anchor - eye, riser.end_a_m - eye}, colour, riser_px, pixel_angle);
    }
    if (riser.line_m.size() >= 2) {
      // A riser line: each segment by its own tension, and red where it touches the capsule.
      for (size_t j = 0; j + 1 < riser.line_m.size(); ++j) {
        const Vec3 a = riser.line_m[j] - eye, b = riser.line_m[j + 1] - eye;
        if ((b - a).squaredNorm() < 1e-12) continue;  // still in the bag
        const bool touching = riser.touching[j] || riser.touching[j + 1];
        const double tension = j < riser.segment_tension_N.size() ? riser.segment_tension_N[j] : 0.0;
        const Vec3 colour = touching ? riserContactColor() : tension > 0 ? riserTensionColor(tension, tension_full_scale_N) : slackRiserColor();
        im.ribbon({a, b}, colour, touching ? 1.6 * riser_px : riser_px, pixel_angle);
      }
      continue;
    }
    std::vector<Vec3> points = riserPolyline(riser);
    for (auto& p : points) p -= eye;
    const bool slack = !riser.taut;
    im.ribbon(points, slack ? slackRiserColor() : riserTensionColor(riser.tension_N, tension_full_scale_N), riser_px, pixel_angle);
  }
  if (!im.lines.empty()) {
    glDisable(GL_CULL_FACE);
    im.line.use();
    im.line.setMat4("u_view_proj", view_proj);
    glBindVertexArray(im.line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, im.line_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(im.lines.size() * sizeof(LineVertex)), im.lines.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(im.lines.size()));
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
}

}  // namespace chutesim::render
