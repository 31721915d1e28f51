#pragma once
// Per-case dispersions: the nominal ScenarioSpec plus a seed and a case index give that case's
// ScenarioSpec (DESIGN.md: scene --dispersions(case index)--> CaseSpec). Each <dispersion> draws
// from its own KeyedStream keyed by its path (mc/random_stream.h), so adding, removing or reordering
// dispersions never changes the draws of the others, and a case is the same alone or in a campaign.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/units.h"
#include "scene/scenario_spec.h"

namespace chutesim::mc {

// One dispersible field of a ScenarioSpec: the path pattern (the same text as the scene's
// dispersionPathRules(), checked by a test) and how to reach the field. Its dimension and the range
// a dispersed value must stay in are the path rule's, which are the grammar's (scene/dispersion_spec.h).
struct DispersibleField {
  std::string_view pattern;
  double (*get)(const ScenarioSpec& spec, const DispersionPathMatch& where);
  void (*set)(ScenarioSpec& spec, const DispersionPathMatch& where, double value);
};

// Every dispersible field, in the order of dispersionPathRules().
const std::vector<DispersibleField>& dispersibleFields();
// The field of a path (with the parachute name and stage filled in `where`), or nullptr.
const DispersibleField* findDispersibleField(std::string_view path, DispersionPathMatch* where);

struct DrawnValue {
  std::string path;
  double value;  // the value applied to the field, SI
};

// The draw of one dispersion (before the mode is applied), from its stream. Truncated normal is
// resampled until inside [min, max], at most 1000 draws, then clamped to the bounds (the scene
// reader requires the bounds to hold >= 2% of the normal's probability, so the clamp happens with
// probability < 2e-9); resampling keeps the exact truncated distribution, which an inverse CDF
// would only approximate.
double drawDispersion(const DispersionSpec& d, std::uint64_t seed, std::uint64_t case_index);

// Applies every dispersion of `nominal` in order and returns the dispersed spec (its dispersions
// kept). When `drawn` is given it receives, per dispersion, the value applied to the field (SI).
// Throws InputError at the dispersion's element, naming the case, for an unknown path or parachute
// or stage, a path dispersed twice, or a dispersed value outside the field's physical range
// (negative mass, a non-positive-definite inertia, ...): the runner reports that case as failed.
ScenarioSpec disperse(const ScenarioSpec& nominal, std::uint64_t seed, std::uint64_t case_index,
                      std::vector<DrawnValue>* drawn);

}  // namespace chutesim::mc
