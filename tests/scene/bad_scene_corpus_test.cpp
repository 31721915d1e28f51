#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <vector>

#include "scene/scenario_reader.h"
#include "scene_test_support.h"

using namespace chutesim;

// Every tests/scene/bad/*.xml starts with <!-- expect: LINE: substring -->: reading it must throw
// one InputError, in that file, at that line, whose one-line message contains the substring.
TEST_CASE("bad scenes: every file in tests/scene/bad fails at the expected line with the expected message") {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(test::sourcePath("tests/scene/bad"))) {
    if (entry.is_regular_file() && entry.path().extension() == ".xml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 25);  // the corpus cannot silently vanish

  const std::regex expect_re(R"(^<!-- expect: (\d+): (.+) -->\s*$)");
  for (const auto& file : files) {
    const std::string path = file.string();
    CAPTURE(path);
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    std::smatch m;
    REQUIRE_MESSAGE(std::regex_match(first, m, expect_re), "first line must be <!-- expect: LINE: substring -->");
    const int line = std::stoi(m[1].str());
    const std::string substring = m[2].str();

    const auto e = test::inputErrorOf([&] { readScenario(path); });
    REQUIRE_MESSAGE(e.has_value(), "no InputError");
    const std::string what = e->what();
    CAPTURE(what);
    CHECK(e->where().file == path);
    CHECK(e->where().line == line);
    CHECK(what.find(substring) != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
    CHECK(what.rfind(path + ":" + std::to_string(line) + ": ", 0) == 0);
  }
}
