#include "cli/antialias_option.h"

#include "core/quoted_input.h"

namespace chutesim::cli {

OptionDecl antialiasOption() {
  return {"antialias", "edge|msaa|none",
          "edge: a post-process pass over each view (default); msaa: multisampling, sharper on thin lines and "
          "slower; none: hard edges, fastest"};
}

OptionDecl msaaOption() {
  return {"msaa", "N", "multisampling with N samples per pixel, 2 to 8 (default 4 with --antialias msaa); 0: none"};
}

Antialiasing readAntialiasing(const Arguments& a) {
  Antialiasing aa;
  const auto name = a.value("antialias");
  if (name) {
    if (*name == "edge") {
      aa.mode = render::Antialias::kEdge;
    } else if (*name == "msaa") {
      aa.mode = render::Antialias::kMultisample;
    } else if (*name == "none") {
      aa.mode = render::Antialias::kNone;
    } else {
      throw UsageError{"--antialias must be edge, msaa or none, got " + quotedInput(*name)};
    }
  }
  if (a.has("msaa")) {
    aa.msaa_samples = static_cast<int>(a.boundedValue("msaa", 4, 0, 8));
    const bool multisample = aa.msaa_samples > 1;
    if (name && aa.mode != (multisample ? render::Antialias::kMultisample : render::Antialias::kNone)) {
      throw UsageError{"--msaa " + std::to_string(aa.msaa_samples) + " contradicts --antialias " + *name};
    }
    aa.mode = multisample ? render::Antialias::kMultisample : render::Antialias::kNone;
  }
  return aa;
}

std::string antialiasingName(const Antialiasing& aa) {
  switch (aa.mode) {
    case render::Antialias::kEdge:
      return "edge pass";
    case render::Antialias::kMultisample:
      return aa.msaa_samples > 1 ? std::to_string(aa.msaa_samples) + "x MSAA" : "none";
    case render::Antialias::kNone:
      return "none";
  }
  return "none";
}

}  // namespace chutesim::cli
