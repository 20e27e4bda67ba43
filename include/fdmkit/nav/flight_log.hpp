#pragma once
// A recorded flight: the CSV written by `fdmkit run` (one header row, numeric cells), read by
// column name for dead reckoning.
#include <string>
#include <vector>

namespace fdmkit {

class FlightLog {
 public:
  // Reads the whole file; throws ModelError naming the file and line for a cell that is not a
  // number or a row of the wrong length, and for a time column that does not increase.
  static FlightLog read(const std::string& path);

  const std::string& path() const { return path_; }
  std::size_t rows() const { return rows_; }
  bool has(const std::string& name) const;
  // The column, or a ModelError naming the file, the column and `needed_for`.
  const std::vector<double>& column(const std::string& name, const std::string& needed_for) const;
  // Every column missing from `names`, checked together so the message lists them all.
  void require(const std::vector<std::string>& names, const std::string& needed_for) const;

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

}  // namespace fdmkit
