#pragma once
// A numeric CSV table read whole: one header row of column names, then rows of numbers. Used by
// `fdmkit compare` for fdmkit runs, JSBSim's output and the NESC reference files alike.
#include <string>
#include <vector>

namespace fdmkit {

struct CsvTable {
  std::string path;
  std::vector<std::string> names;             // header cells, in file order (may repeat)
  std::vector<std::vector<double>> columns;   // columns[c][row]; an empty cell is NaN (a gap)
  std::vector<int> lines;                     // file line of each row (1-based), for messages

  std::size_t rows() const { return lines.size(); }
  // The first column of that name, or -1.
  int index_of(const std::string& name) const;
};

// Reads the file. Throws ModelError naming the file, the line and the column for: a file that
// cannot be opened or has no header, a row with another number of cells than the header, a cell
// that is not a number, and a NaN or infinity written out. An empty cell is read as a gap (NaN)
// rather than refused: published reference files leave cells empty where a tool wrote nothing.
CsvTable read_csv_table(const std::string& path);

// The same from text in memory; `label` names it in errors.
CsvTable parse_csv_table(const std::string& text, const std::string& label);

}  // namespace fdmkit
