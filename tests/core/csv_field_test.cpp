// CSV text fields written as the reader reads them back (core/csv_field.h, core/csv_reader.h).
#include "core/csv_field.h"
#include "strict_test.h"

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/csv_reader.h"

using namespace chutesim;

TEST_CASE("csv fields: quoted only when needed, or always on one line, and read back as written") {
  CHECK(csvField("drogue_1") == "drogue_1");
  CHECK(csvField("a,b") == "\"a,b\"");
  CHECK(csvField("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(csvQuotedLine("plain") == "\"plain\"");
  CHECK(csvQuotedLine("two\nlines\r") == "\"two lines \"");

  const std::string path = (std::filesystem::temp_directory_path() / ("chutesim_csv_field_" + std::to_string(::getpid()) + ".csv")).string();
  {
    std::ofstream out(path);
    out << "a,b\n" << csvField("x, \"y\"") << "," << csvQuotedLine("m,\"n\"\nend") << "\n";
  }
  CsvReader in(path, "test file");
  REQUIRE(in.next());
  REQUIRE(in.next());
  REQUIRE(in.size() == 2);
  CHECK(in.field(0) == "x, \"y\"");
  CHECK(in.field(1) == "m,\"n\" end");
  CHECK_FALSE(in.next());
  std::filesystem::remove(path);
}
