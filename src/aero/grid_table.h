#pragma once
// A table read from CSV: a header row names each column with its unit ("alpha_deg", "mach", "Cm"),
// then rows of numbers. One or two independent columns form a full rectangular grid; the remaining
// columns are interpolated linearly (bilinearly on two axes). Errors name the file and line.
#include <string>
#include <vector>

namespace chutesim {

class GridTable {
 public:
  // Reads `path`. `axes` are the independent column names (one or two, e.g. {"alpha_deg", "mach"});
  // `values` are the dependent columns required. Any other column is an error. With one axis, a
  // nonempty `optional_axis` becomes the second axis when the header names it (a table that may or
  // may not depend on Mach); axisCount() then says which. Throws InputError.
  static GridTable load(const std::string& path, const std::vector<std::string>& axes,
                        const std::vector<std::string>& values, const std::string& optional_axis = "");
  // Parses CSV text as if it were the file `name` (used by load and by tests and fuzzers).
  static GridTable parse(const std::string& text, const std::string& name, std::vector<std::string> axes,
                         const std::vector<std::string>& values, const std::string& optional_axis = "");

  // Interpolates column `value_index` (index into `values`) at x (and y for two axes); outside the
  // grid the end value holds (clamped). A periodic first axis wraps instead of clamping.
  double eval(int value_index, double x, double y = 0.0) const;

  void setPeriodic(double period) { m_period = period; }  // first axis only
  const std::vector<double>& axis(int i) const { return m_axis[i]; }
  int axisCount() const { return m_naxes; }
  const std::string& name() const { return m_name; }

 private:
  std::string m_name;
  std::vector<double> m_axis[2];
  double m_step[2] = {0.0, 0.0};  // an evenly spaced axis's step (a direct cell index), else 0
  std::vector<std::vector<double>> m_values;  // [value][ix * ny + iy]
  int m_naxes = 1;
  double m_period = 0.0;
};

}  // namespace chutesim
