#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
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

  // Parses "<!-- expect: LINE: substring -->" into its two parts; false if the line has another form.
  const auto parseExpect = [](std::string text, int* line, std::string* substring) {
    const std::string head = "<!-- expect: ", tail = " -->";
    while (!text.empty() && (text.back() == ' ' || text.back() == '\r' || text.back() == '\t')) text.pop_back();
    if (text.rfind(head, 0) != 0 || text.size() < head.size() + tail.size() ||
        text.compare(text.size() - tail.size(), tail.size(), tail) != 0) {
      return false;
    }
    const std::string body = text.substr(head.size(), text.size() - head.size() - tail.size());
    const size_t colon = body.find(": ");
    if (colon == std::string::npos || colon == 0 || body.find_first_not_of("0123456789") != colon) return false;
    *line = std::stoi(body.substr(0, colon));
    *substring = body.substr(colon + 2);
    return !substring->empty();
  };
  // A SUBCASE per file: doctest runs the case once per file, so every failing file is reported, not
  // only the first (a REQUIRE ends its own file's subcase).
  for (const auto& file : files) {
    const std::string name = file.filename().string();
    SUBCASE(name.c_str()) {
      const std::string path = file.string();
      CAPTURE(path);
      std::ifstream in(path);
      std::string first;
      std::getline(in, first);
      int line = 0;
      std::string substring;
      REQUIRE_MESSAGE(parseExpect(first, &line, &substring), "first line must be <!-- expect: LINE: substring -->");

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
}
