#pragma once
// The antialiasing options of the verbs that draw (render, bench --render; mc --render-worst draws
// with the default):
// --antialias edge|msaa|none and --msaa N.
#include <string>

#include "cli/arguments.h"
#include "render/antialias.h"

namespace chutesim::cli {

struct Antialiasing {
  render::Antialias mode = render::Antialias::kEdge;
  int msaa_samples = 4;  // with kMultisample
};

// The two options' help lines, for a verb's option table.
OptionDecl antialiasOption();
OptionDecl msaaOption();

// `--msaa N` alone is multisampling with N samples (0 or 1: none), as before the edge pass; with
// `--antialias msaa` it sets the samples (default 4). A bad name, N outside [0, 8], or `--msaa`
// with another --antialias is a UsageError.
Antialiasing readAntialiasing(const Arguments& a);

// "edge pass", "4x MSAA" or "none", for reports.
std::string antialiasingName(const Antialiasing& aa);

}  // namespace chutesim::cli
