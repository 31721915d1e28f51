#include "scene/scene_digest.h"

#include "core/input_file.h"
#include "core/sha256.h"

namespace chutesim {
namespace {

// Backslash escapes for the characters that delimit the canonical form, so that no two trees share
// one text.
void appendEscaped(std::string& out, const std::string& text) {
  for (const char ch : text) {
    if (ch == '\\' || ch == '"' || ch == '<' || ch == '>' || ch == '=') out += '\\';
    out += ch;
  }
}

void appendCanonical(std::string& out, const XmlNode& node) {
  out += '<';
  appendEscaped(out, node.tag);
  for (const XmlAttribute& a : node.attributes) {
    out += ' ';
    appendEscaped(out, a.name);
    out += "=\"";
    appendEscaped(out, a.value);
    out += '"';
  }
  out += '>';
  for (const XmlNode& child : node.children) appendCanonical(out, child);
  out += "</>";
}

std::string fileDigest(const std::string& path, const std::string& what, std::size_t max_bytes) {
  return sha256Hex(readInputFile(path, SourceLoc{}, what, max_bytes));
}

}  // namespace

std::string resolvedSceneDigest(const XmlNode& node) {
  std::string text;
  appendCanonical(text, node);
  return sha256Hex(text);
}

std::vector<std::pair<std::string, std::string>> sceneInputDigests(const ScenarioSpec& spec) {
  const CapsuleAeroSpec& aero = spec.vehicle.aero;
  std::vector<std::pair<std::string, std::string>> out = {
      {"scene", spec.resolved_sha256},
      {"static_alpha table", fileDigest(aero.static_alpha_table, "aero table static_alpha", kMaxTableFileBytes)},
      {"static_beta table", fileDigest(aero.static_beta_table, "aero table static_beta", kMaxTableFileBytes)},
      {"damping table", fileDigest(aero.damping_table, "aero table damping", kMaxTableFileBytes)}};
  if (!spec.vehicle.mesh.empty()) out.emplace_back("mesh", fileDigest(spec.vehicle.mesh, "mesh", kMaxMeshFileBytes));
  return out;
}

}  // namespace chutesim
