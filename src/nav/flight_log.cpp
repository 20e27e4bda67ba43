#include "fdmkit/nav/flight_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "fdmkit/io/error.hpp"

namespace fdmkit {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(std::move(cell));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

FlightLog FlightLog::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path, 0, "", "cannot open the flight CSV");
  FlightLog log;
  log.path_ = path;
  std::string line;
  if (!std::getline(in, line)) throw ModelError(path, 1, "", "empty file; expected a header row of column names");
  log.names_ = split(line);
  log.columns_.resize(log.names_.size());
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const auto cells = split(line);
    if (cells.size() != log.names_.size())
      throw ModelError(path, line_no, "", "expected " + std::to_string(log.names_.size()) + " cells (as in the header), got " +
                                              std::to_string(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v = 0.0;
      const char* b = cells[i].data();
      const char* e = b + cells[i].size();
      const auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
        throw ModelError(path, line_no, log.names_[i], "expected a finite number, got '" + cells[i] + "'");
      log.columns_[i].push_back(v);
    }
    ++log.rows_;
  }
  if (log.has("time_s")) {
    const auto& t = log.column("time_s", "");
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1]))
        throw ModelError(path, static_cast<int>(i) + 2, "time_s", "expected strictly increasing times");
  }
  return log;
}

bool FlightLog::has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& FlightLog::column(const std::string& name, const std::string& needed_for) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end())
    throw ModelError(path_, 1, name, "missing column" + (needed_for.empty() ? "" : " (needed for " + needed_for + ")"));
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

void FlightLog::require(const std::vector<std::string>& names, const std::string& needed_for) const {
  std::string missing;
  for (const auto& n : names)
    if (!has(n)) missing += (missing.empty() ? "" : ", ") + n;
  if (!missing.empty())
    throw ModelError(path_, 1, "", "missing column(s) " + missing + " (needed for " + needed_for + ")");
}

}  // namespace fdmkit
