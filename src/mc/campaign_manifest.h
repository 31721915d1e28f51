#pragma once
// DIR/campaign.json: what a campaign folder holds (scene, seed, cases, strategies, shard), written
// when the campaign starts. A resume must be of the same campaign, shards merge only when they are
// of one campaign, and `chutesim plot` finds the scene and seed of a case here.
#include <cstdint>
#include <string>
#include <vector>

namespace chutesim::mc {

struct CampaignManifest {
  std::string scene;                 // absolute path of the scene file
  std::uint64_t seed = 1;
  long cases = 0;                    // all shards together
  std::vector<std::string> strategies;
  int shard_index = 0;               // K of K/N; a merged folder has K = 0, N = 1
  int shard_count = 1;
  double oracle_grid_s = 0.1;
};

std::string manifestJson(const CampaignManifest& m);
void writeManifest(const CampaignManifest& m, const std::string& path);
// Reads what writeManifest wrote; throws std::runtime_error naming the file for anything else.
CampaignManifest readManifest(const std::string& path);
// "" when `b` is the same campaign as `a` (shards may differ when `same_shard` is false), else
// what differs, e.g. "seed 1 vs 2".
std::string manifestDifference(const CampaignManifest& a, const CampaignManifest& b, bool same_shard);

}  // namespace chutesim::mc
