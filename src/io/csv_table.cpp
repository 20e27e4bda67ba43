#include "fdmkit/io/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "fdmkit/io/error.hpp"

namespace fdmkit {
namespace {

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && (s[b] == ' ' || s[b] == '\t')) ++b;
  s.erase(0, b);
  // A quoted header cell ("alt_msl_m") is read without its quotes.
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

int CsvTable::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable parse_csv_table(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  CsvTable t;
  t.path = label;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!blank(line)) break;
  }
  if (blank(line)) throw ModelError(label, 0, "", "empty file; expected a header row of column names");
  t.names = split(line);
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (t.names[i].empty())
      throw ModelError(label, line_no, "", "header cell " + std::to_string(i + 1) + " is empty; expected a column name");
  t.columns.resize(t.names.size());
  const std::size_t n = t.names.size();
  while (std::getline(in, line)) {
    ++line_no;
    if (blank(line)) continue;
    const auto cells = split(line);
    if (cells.size() != n)
      throw ModelError(label, line_no, "", "expected " + std::to_string(n) + " cells (as in the header), got " +
                                               std::to_string(cells.size()));
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& c = cells[i];
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!c.empty()) {
        const char* b = c.data();
        if (*b == '+') ++b;  // from_chars refuses a leading '+'
        const char* e = c.data() + c.size();
        const auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e)
          throw ModelError(label, line_no, t.names[i], "expected a number, got '" + c + "'");
        if (!std::isfinite(v))
          throw ModelError(label, line_no, t.names[i], "expected a finite number, got '" + c + "'");
      }
      t.columns[i].push_back(v);
    }
    t.lines.push_back(line_no);
  }
  return t;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, 0, "", "cannot open the CSV file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_csv_table(ss.str(), path);
}

}  // namespace fdmkit
