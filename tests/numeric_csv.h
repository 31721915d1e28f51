#pragma once
// Test helpers for the shipped numeric tables (issue 18's variants of them): read a CSV of numbers
// into its header and rows, write a variant back, and place it in a file of this process's own.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace chutesim::test {

struct NumericCsv {
  std::string header;                     // the first line that is not a # comment
  std::vector<std::vector<double>> rows;  // every later line that is not blank or a comment
};

inline NumericCsv readNumericCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  NumericCsv out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (out.header.empty()) {
      out.header = line;
      continue;
    }
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    out.rows.push_back(v);
  }
  return out;
}

// Every value to 17 significant digits, so that a copy of a table reads back bit for bit.
inline std::string numericCsvText(const NumericCsv& t) {
  std::ostringstream o;
  o.precision(17);
  o << t.header << "\n";
  for (const auto& v : t.rows) {
    for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << v[i];
    o << "\n";
  }
  return o.str();
}

// `text` in the temporary folder under `name` made this process's own (suites may run side by side).
inline std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path.string();
}

}  // namespace chutesim::test
