// Campaign summary with riser lines (issue 7): cases.csv carries riser_contact, contact_zones,
// peak_contact_force_N and riser_damage_J, and summary.json gains them per strategy: the count of
// cases with contact, the cases per zone, the largest peak and the mean and largest damage.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "mc/campaign_summary.h"

using namespace chutesim;

TEST_CASE("campaign summary: riser contact columns are summed per strategy, failed cases left out") {
  const std::string path = (std::filesystem::temp_directory_path() / ("chutesim_contact_" + std::to_string(::getpid()) + ".csv")).string();
  {
    std::ofstream out(path);
    out << "case,strategy,outcome,min_alpha_total_deg,apex_forward,alpha_at_bag_extraction_deg,beta_at_bag_extraction_deg,"
           "riser_contact,contact_zones,peak_contact_force_N,riser_damage_J,wall_time_s\n"
        << "0,time,completed,100,0,150,0,1,forward_bay_cover;backshell,20000,300,1\n"
        << "1,time,completed,80,1,140,0,0,,500,0.5,1\n"
        << "2,time,completed,60,1,130,0,1,backshell,90000,1200,1\n"
        << "3,time,numeric_fault,180,0,0,0,1,heat_shield,1e9,1e9,1\n";
  }
  const mc::CampaignSummary s = mc::summarizeCases(path);
  std::filesystem::remove(path);
  REQUIRE(s.strategies.size() == 1);
  const mc::StrategySummary& t = s.strategies[0];
  CHECK(t.has_contact);
  CHECK(t.n == 3);
  CHECK(t.riser_contact == 2);
  REQUIRE(t.contact_zones.size() == 2);
  CHECK(t.contact_zones[0] == std::make_pair(std::string("forward_bay_cover"), 1L));
  CHECK(t.contact_zones[1] == std::make_pair(std::string("backshell"), 2L));
  CHECK(t.peak_contact_force_N == 90000);
  CHECK(t.max_riser_damage_J == 1200);
  CHECK(t.riser_damage.mean == doctest::Approx((300 + 0.5 + 1200) / 3.0));
  const std::string json = mc::summaryJson(s);
  CHECK(json.find("\"riser_contact\": 2") != std::string::npos);
  CHECK(json.find("\"contact_zones\": {\"forward_bay_cover\": 1, \"backshell\": 2}") != std::string::npos);
  CHECK(json.find("\"peak_contact_force_N\": 90000") != std::string::npos);
}
