#include "aero/grid_table.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/number_format.h"
#include "core/quoted_input.h"

namespace chutesim {

namespace {

// One CSV data row with the 1-based line it came from.
struct Row {
  int line = 0;
  std::vector<double> fields;
};

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// Strict number: the whole field must be one finite decimal or exponent literal ("+" allowed).
bool parseNumber(std::string_view field, double* out, bool* finite) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, *out, std::chars_format::general);
  if (result.ec != std::errc() || result.ptr != end) return false;
  *finite = std::isfinite(*out);
  return true;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& element,
                       const std::string& message) {
  throw InputError(SourceLoc{file, line, element}, message);
}

// The axis's spacing when it is even to 1e-9 of a step, else 0 (locate then searches).
double evenStep(const std::vector<double>& axis) {
  if (axis.size() < 2) return 0.0;
  const double step = (axis.back() - axis.front()) / static_cast<double>(axis.size() - 1);
  if (!(step > 0)) return 0.0;
  for (size_t k = 0; k < axis.size(); ++k) {
    if (std::abs(axis[k] - (axis.front() + static_cast<double>(k) * step)) > 1e-9 * step) return 0.0;
  }
  return step;
}

// 's' for messages, bounded (core/quoted_input.h): a header may be any file's first line.
std::string quoted(std::string_view s) { return quotedInput(s); }

}  // namespace

GridTable GridTable::load(const std::string& path, const std::vector<std::string>& axes,
                          const std::vector<std::string>& values, const std::string& optional_axis) {
  return parse(readInputFile(path, SourceLoc{}, "table file", kMaxTableFileBytes), path, axes, values,
               optional_axis);
}

GridTable GridTable::parse(const std::string& text, const std::string& name, std::vector<std::string> axes,
                           const std::vector<std::string>& values, const std::string& optional_axis) {
  assert(axes.size() == 1 || axes.size() == 2);
  assert(optional_axis.empty() || axes.size() == 1);
  // Header and data rows; '#' comment lines and blank lines are skipped but keep their line numbers.
  std::vector<std::string_view> header;
  int header_line = 0;
  std::vector<Row> rows;
  std::vector<std::string> wanted = axes;
  wanted.insert(wanted.end(), values.begin(), values.end());
  std::vector<int> source(wanted.size(), -1);  // wanted index -> header column
  const std::string_view all(text);
  int line_no = 0;
  size_t pos = 0;
  while (pos < all.size()) {
    const size_t nl = all.find('\n', pos);
    const std::string_view raw =
        all.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? all.size() : nl + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = splitFields(line);
    if (header_line == 0) {
      header_line = line_no;
      header = fields;
      if (!optional_axis.empty() && std::find(header.begin(), header.end(), optional_axis) != header.end()) {
        axes.push_back(optional_axis);
        wanted.insert(wanted.begin() + 1, optional_axis);
        source.push_back(-1);
      }
      // Header: every column known, none twice, none missing.
      for (size_t i = 0; i < header.size(); ++i) {
        const std::string col(header[i]);
        if (col.empty()) {
          fail(name, header_line, "", "empty column name in header (column " + std::to_string(i + 1) + ")");
        }
        const auto it = std::find(wanted.begin(), wanted.end(), col);
        if (it == wanted.end()) fail(name, header_line, col, "unknown column " + quoted(col));
        const size_t w = static_cast<size_t>(it - wanted.begin());
        if (source[w] >= 0) fail(name, header_line, col, "duplicate column " + quoted(col));
        source[w] = static_cast<int>(i);
      }
      for (size_t w = 0; w < wanted.size(); ++w) {
        if (source[w] < 0) fail(name, header_line, wanted[w], "missing column " + quoted(wanted[w]));
      }
      continue;
    }
    if (fields.size() != header.size()) {
      fail(name, line_no, "",
           "ragged row: expected " + std::to_string(header.size()) + " fields, found " +
               std::to_string(fields.size()));
    }
    Row row{line_no, std::vector<double>(fields.size())};
    for (size_t i = 0; i < fields.size(); ++i) {
      bool finite = false;
      if (!parseNumber(fields[i], &row.fields[i], &finite)) {
        fail(name, line_no, std::string(header[i]),
             "non-numeric value " + quoted(fields[i]) + " in column " + quoted(header[i]));
      }
      if (!finite) {
        fail(name, line_no, std::string(header[i]),
             "non-finite value " + quoted(fields[i]) + " in column " + quoted(header[i]));
      }
    }
    rows.push_back(std::move(row));
  }
  if (header_line == 0) fail(name, std::max(line_no, 1), "", "empty table: no header row");

  if (rows.empty()) fail(name, header_line, "", "table has a header but no data rows");

  GridTable table;
  table.m_name = name;
  table.m_naxes = static_cast<int>(axes.size());
  const size_t col_x = static_cast<size_t>(source[0]);
  const auto x_of = [&](const Row& r) { return r.fields[col_x]; };

  // Rows must list the grid first-axis-major with both axes strictly increasing: for two axes every block
  // of equal first-axis value repeats the same second-axis values (a full rectangular grid).
  if (table.m_naxes == 1) {
    for (size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && !(x_of(rows[i]) > x_of(rows[i - 1]))) {
        fail(name, rows[i].line, axes[0], "axis " + quoted(axes[0]) + " not strictly increasing");
      }
      table.m_axis[0].push_back(x_of(rows[i]));
    }
  } else {
    const size_t col_y = static_cast<size_t>(source[1]);
    const auto y_of = [&](const Row& r) { return r.fields[col_y]; };
    std::vector<double>& ys = table.m_axis[1];
    size_t i = 0;
    for (; i < rows.size() && x_of(rows[i]) == x_of(rows[0]); ++i) {
      if (i > 0 && !(y_of(rows[i]) > y_of(rows[i - 1]))) {
        fail(name, rows[i].line, axes[1], "axis " + quoted(axes[1]) + " not strictly increasing");
      }
      ys.push_back(y_of(rows[i]));
    }
    const size_t ny = ys.size();
    for (size_t k = 0; k < rows.size(); ++k) {
      const Row& r = rows[k];
      const size_t iy = k % ny;
      if (iy == 0) {
        if (k > 0 && !(x_of(r) > x_of(rows[k - 1]))) {
          fail(name, r.line, axes[0], "axis " + quoted(axes[0]) + " not strictly increasing");
        }
        table.m_axis[0].push_back(x_of(r));
      } else if (x_of(r) != x_of(rows[k - 1])) {
        fail(name, r.line, axes[0],
             "grid not full: " + axes[0] + " = " + formatNumber(x_of(rows[k - 1])) + " has " +
                 std::to_string(iy) + " of " + std::to_string(ny) + " " + axes[1] + " values");
      }
      if (y_of(r) != ys[iy]) {
        fail(name, r.line, axes[1],
             "grid not rectangular: expected " + axes[1] + " = " + formatNumber(ys[iy]) + ", found " +
                 formatNumber(y_of(r)));
      }
    }
    if (rows.size() % ny != 0) {
      fail(name, rows.back().line, axes[0],
           "grid not full: " + axes[0] + " = " + formatNumber(x_of(rows.back())) + " has " +
               std::to_string(rows.size() % ny) + " of " + std::to_string(ny) + " " + axes[1] + " values");
    }
  }
  for (int a = 0; a < table.m_naxes; ++a) {
    if (table.m_axis[a].size() < 2) {
      fail(name, header_line, axes[static_cast<size_t>(a)],
           "axis " + quoted(axes[static_cast<size_t>(a)]) + " needs at least 2 points, found " +
               std::to_string(table.m_axis[a].size()));
    }
  }

  // Dependent columns in row order, which is ix * ny + iy by the checks above.
  table.m_values.assign(values.size(), std::vector<double>(rows.size()));
  for (size_t v = 0; v < values.size(); ++v) {
    const size_t col = static_cast<size_t>(source[axes.size() + v]);
    for (size_t k = 0; k < rows.size(); ++k) table.m_values[v][k] = rows[k].fields[col];
  }
  for (int a = 0; a < table.m_naxes; ++a) table.m_step[a] = evenStep(table.m_axis[a]);
  return table;
}

namespace {

// Cell index and weight on a strictly increasing axis, clamped to the ends: x lies in
// [axis[i], axis[i + 1]] with weight t in [0, 1] on axis[i + 1]. An evenly spaced axis (`step` > 0)
// guesses the cell from x and corrects the guess by the same comparisons a search makes, so the
// cell (axis[i] <= x < axis[i + 1]) is the search's, bit for bit, in O(1) (issue 19: the tables
// are looked up several times a step).
void locate(const std::vector<double>& axis, double step, double x, size_t* i, double* t) {
  const size_t n = axis.size();
  if (!(x > axis.front())) {  // also catches NaN, which then yields the first value
    *i = 0;
    *t = 0.0;
    return;
  }
  if (x >= axis.back()) {
    *i = n - 2;
    *t = 1.0;
    return;
  }
  size_t lo = 0;
  if (step > 0) {
    lo = std::min(static_cast<size_t>((x - axis.front()) / step), n - 2);
    while (axis[lo + 1] <= x) ++lo;  // ends: axis.back() > x
    while (axis[lo] > x) --lo;       // and axis.front() < x
  } else {
    lo = static_cast<size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin()) - 1;
  }
  *i = lo;
  *t = (x - axis[lo]) / (axis[lo + 1] - axis[lo]);
}

}  // namespace

double GridTable::eval(int value_index, double x, double y) const {
  assert(value_index >= 0 && static_cast<size_t>(value_index) < m_values.size());
  const std::vector<double>& v = m_values[static_cast<size_t>(value_index)];
  const std::vector<double>& xs = m_axis[0];
  const size_t ny = m_naxes == 2 ? m_axis[1].size() : 1;

  // First axis: a cell (ix0, ix1) and weight tx; a periodic axis wraps x into [x0, x0 + period) and, when
  // the table stops short of x0 + period, closes the gap with a cell from the last point to the first.
  size_t ix0 = 0, ix1 = 0;
  double tx = 0.0;
  if (m_period > 0.0 && std::isfinite(x)) {
    double w = std::fmod(x - xs.front(), m_period);
    if (w < 0.0) w += m_period;
    w += xs.front();
    const double span_end = xs.front() + m_period;
    if (w > xs.back() && xs.back() < span_end) {
      ix0 = xs.size() - 1;
      ix1 = 0;
      tx = (w - xs.back()) / (span_end - xs.back());
    } else {
      locate(xs, m_step[0], w, &ix0, &tx);
      ix1 = ix0 + 1;
    }
  } else {
    locate(xs, m_step[0], x, &ix0, &tx);
    ix1 = ix0 + 1;
  }

  if (ny == 1) return v[ix0] + tx * (v[ix1] - v[ix0]);
  size_t iy0 = 0;
  double ty = 0.0;
  locate(m_axis[1], m_step[1], y, &iy0, &ty);
  const size_t iy1 = iy0 + 1;
  const double lo = v[ix0 * ny + iy0] + ty * (v[ix0 * ny + iy1] - v[ix0 * ny + iy0]);
  const double hi = v[ix1 * ny + iy0] + ty * (v[ix1 * ny + iy1] - v[ix1 * ny + iy0]);
  return lo + tx * (hi - lo);
}

}  // namespace chutesim
