#pragma once
// DIR/campaign.json: what a campaign folder holds, written when the campaign starts. A campaign is
// identified by what it flies, not where its scene was (issue 13): the digest of the resolved scene
// and of every file it reads, the seed, the cases, the strategies, the oracle grid and the program
// version. A resume must be of the same campaign and shards merge only when they are of one; the
// same scene from another folder is the same campaign, an edited one is not. `chutesim plot` finds
// the scene of a case here, and refuses it when it no longer has the digests.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scene/scenario_spec.h"

namespace chutesim::mc {

constexpr long kMaxCampaignCases = 10000000;  // the bound of --cases

struct CampaignManifest {
  std::string program;               // "chutesim 0.1.0": a new version may fly a case differently
  std::string scene;                 // absolute path of the scene file, where it was (information)
  // (what, SHA-256) of the resolved scene and each file it reads (scene/scene_digest.h), by name.
  std::vector<std::pair<std::string, std::string>> inputs;
  std::uint64_t seed = 1;
  long cases = 0;                    // all shards together
  std::vector<std::string> strategies;
  int shard_index = 0;               // K of K/N; a merged folder has K = 0, N = 1
  int shard_count = 1;
  double oracle_grid_s = 0.1;
};

// The program's name and version, as campaign.json holds it.
std::string programVersion();

// The manifest of a campaign of `nominal` (its digests computed here; InputError if a file the scene
// reads can no longer be read).
CampaignManifest campaignManifest(const ScenarioSpec& nominal, std::uint64_t seed, long cases,
                                  const std::vector<std::string>& strategies, int shard_index, int shard_count,
                                  double oracle_grid_s);

// SHA-256 over everything that identifies the campaign (all but the scene's path and the shard).
std::string campaignDigest(const CampaignManifest& m);

std::string manifestJson(const CampaignManifest& m);
void writeManifest(const CampaignManifest& m, const std::string& path);
// Reads what writeManifest wrote, through a JSON parser; every field is checked (types, ranges,
// strategy names) and the digest must match the fields. Throws InputError naming the file.
CampaignManifest readManifest(const std::string& path);
// "" when `b` is the same campaign as `a` (shards may differ when `same_shard` is false), else
// what differs, e.g. "seed 1 vs 2" or "the content of damping table differs".
std::string manifestDifference(const CampaignManifest& a, const CampaignManifest& b, bool same_shard);

}  // namespace chutesim::mc
