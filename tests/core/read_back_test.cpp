// Reading back what chutesim wrote (issue 13): the checked number parser, the CSV reader's places
// and torn lines, and JSON parse errors at their line and column. Each message must name the file,
// the line and the column, and quote the bad text bounded.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/checked_number.h"
#include "core/csv_reader.h"
#include "core/input_error.h"
#include "core/json_file.h"

using namespace chutesim;

namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

std::string scratchFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("chutesim_read_back_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

SourceLoc cell(int line, int column) {
  SourceLoc at = fileLocation("cases.csv", line);
  at.column = column;
  at.element = "case";
  return at;
}

}  // namespace

TEST_CASE("checked numbers: the whole text, or an error at file:line:column") {
  CHECK(checkedNumber("1.5", cell(2, 1)) == 1.5);
  CHECK(checkedNumber("-2e-3", cell(2, 1)) == -2e-3);
  CHECK(std::isnan(checkedNumber("nan", cell(2, 1), NonFinite::kAllowed)));
  CHECK(messageOf([] { checkedNumber("nan", cell(2, 1)); }) == "cases.csv:2:1: <case>: 'nan' is not a finite number");
  CHECK(messageOf([] { checkedNumber("1.5x", cell(3, 7)); }) == "cases.csv:3:7: <case>: '1.5x' is not a number");
  CHECK(messageOf([] { checkedNumber(" 1", cell(3, 7)); }) == "cases.csv:3:7: <case>: ' 1' is not a number");
  CHECK(messageOf([] { checkedNumber("", cell(3, 7)); }) == "cases.csv:3:7: <case>: '' is not a number");
  CHECK(checkedInteger("42", cell(2, 1), 0, 99) == 42);
  CHECK(messageOf([] { checkedInteger("1e3", cell(2, 1), 0, 9999); }) == "cases.csv:2:1: <case>: '1e3' is not an integer");
  CHECK(messageOf([] { checkedInteger("999999999999", cell(2, 1), 0, 5); }) ==
        "cases.csv:2:1: <case>: '999999999999' is out of range [0, 5]");
  CHECK(messageOf([] { checkedInteger("99999999999999999999999", cell(2, 1), 0, 5); }) ==
        "cases.csv:2:1: <case>: '99999999999999999999999' is out of range [0, 5]");
  CHECK(messageOf([] { checkedInteger("-1", cell(2, 1), 0, 5); }) == "cases.csv:2:1: <case>: '-1' is out of range [0, 5]");
  // A long bad value is quoted bounded: 60 characters and its length.
  const std::string long_text(5000, '7');
  const std::string m = messageOf([&] { checkedInteger(long_text + "x", cell(2, 1), 0, 5); });
  CHECK(m.size() < 200);
  CHECK(m.find("5001 bytes") != std::string::npos);
}

TEST_CASE("csv reader: fields, quoted fields, places and a torn last line") {
  const std::string path = scratchFile("rows.csv", "case,strategy,diagnostic\n0,time,\"a, \"\"quoted\"\" one\"\n12,bad,x\n3,ti");
  CsvReader in(path, "cases file");
  REQUIRE(in.next());
  in.takeHeader();
  CHECK(in.columnOf("diagnostic") == 2);
  CHECK_FALSE(in.hasColumn("nothing"));
  REQUIRE(in.next());
  CHECK_FALSE(in.torn());
  CHECK(in.field(2) == "a, \"quoted\" one");
  CHECK(in.integer(0, 0, 10) == 0);
  REQUIRE(in.next());
  CHECK(in.at(1).column == 4);  // "12," is three characters
  CHECK(messageOf([&] { in.integer(1, 0, 10); }) == path + ":3:4: <strategy>: 'bad' is not an integer");
  CHECK(messageOf([&] { in.field(5); }).find(":3: <field 6>: the line has 3 fields, not 6") != std::string::npos);
  REQUIRE(in.next());
  CHECK(in.torn());  // no newline: an interrupted write
  CHECK_FALSE(in.next());
  CHECK(messageOf([&] { in.columnOf("nothing"); }) == path + ":1: no column 'nothing'");
  CHECK(messageOf([] { CsvReader("/nonexistent/cases.csv", "cases file"); }).find("cannot read the cases file") !=
        std::string::npos);
  std::filesystem::remove(path);
}

TEST_CASE("json files: a parse error at its line and column; fields typed and ranged") {
  CHECK(messageOf([] { parseJsonText("{\n  \"a\": 1,\n  \"b\": tru\n}\n", "x.json"); }).rfind("x.json:3:", 0) == 0);
  CHECK(messageOf([] { parseJsonText("{\"a\": NaN}", "x.json"); }).rfind("x.json:1:7: not valid JSON", 0) == 0);
  CHECK(messageOf([] { parseJsonText("[1, 2]", "x.json"); }) == "x.json:1: not a JSON object");
  const Json j = parseJsonText("{\"n\": 4, \"big\": 999999999999, \"neg\": -1, \"s\": \"t\", \"x\": 1.5, \"z\": null}", "x.json");
  CHECK(jsonIntegerField(j, "n", "x.json", 1, 10) == 4);
  CHECK(messageOf([&] { jsonIntegerField(j, "big", "x.json", 1, 10); }) == "x.json: \"big\" is out of range [1, 10]");
  CHECK(messageOf([&] { jsonUnsignedField(j, "neg", "x.json", 0, 10); }) == "x.json: \"neg\" should be a whole number >= 0");
  CHECK(messageOf([&] { jsonIntegerField(j, "x", "x.json", 1, 10); }) == "x.json: \"x\" should be a whole number");
  CHECK(messageOf([&] { jsonStringField(j, "n", "x.json"); }) == "x.json: \"n\" should be a string");
  CHECK(messageOf([&] { jsonMember(j, "gone", "x.json"); }) == "x.json: \"gone\" is missing");
  CHECK(jsonNumberField(j, "x", "x.json") == 1.5);
  CHECK(std::isnan(jsonNumberField(j, "z", "x.json", true)));
  CHECK(messageOf([&] { jsonNumberField(j, "z", "x.json"); }) == "x.json: \"z\" should be a number");
}
