// Errors in one of many [[aero.table]] say which table, and a bad element of a multi-line array
// is reported at its own line. The file is the bundled C172, which has four tables.
#include <gtest/gtest.h>

#include <string>

#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/error.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

using testing::lines_starting_with;
using testing::read_text;
using testing::replace_line;

// Loads the C172 with one line changed; the message and the 1-based line of `changed_prefix`.
std::pair<std::string, int> c172_error(const std::string& prefix, const std::string& replacement,
                                       const std::string& changed_prefix) {
  testing::TempDir dir("aero_toml");
  const std::string text = replace_line(read_text(testing::source_dir() + "/aircraft/c172.toml"), prefix, replacement);
  const std::string path = dir.write("c172.toml", text);
  const auto lines = lines_starting_with(text, changed_prefix);
  EXPECT_EQ(lines.size(), 1u);
  try {
    load_aircraft(path);
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    return {msg.substr(msg.find(':') + 1), lines.empty() ? -1 : lines[0]};  // without the temporary path
  }
  return {"no error", 0};
}

TEST(AeroToml, NanInAMultiLineTableNamesItsLineElementAndTable) {
  // Before: "c172.toml:118: key 'aero.table.values': expected finite numbers" (the line of
  // `values = [`, and no word of which of the four tables).
  const auto [msg, line] = c172_error("[0.71, 0.71, 0.71, 0.71],", "  [0.71, nan, 0.71, 0.71],", "[0.71, nan");
  EXPECT_EQ(msg, std::to_string(line) + ": key 'aero.table.values': expected finite numbers, got nan at "
                 "values[1][1] (in [[aero.table]] 1 of 4: CL over alpha_deg, flap_deg)");
}

TEST(AeroToml, NanInTheLastTableSaysItIsTheFourth) {
  const auto [msg, line] = c172_error("values = [0.05, 0.62,", "values = [0.05, 0.62, inf, 0.95, 0.62, 0.28, 0.06, "
                                      "0.0, 0.0, 0.06, 0.25, 0.62, 0.95, 1.28, 0.62, 0.05]", "values = [0.05, 0.62, inf");
  EXPECT_EQ(msg, std::to_string(line) + ": key 'aero.table.values': expected finite numbers, got inf at values[2] "
                 "(in [[aero.table]] 4 of 4: CD over alpha_deg)");
}

TEST(AeroToml, NanInABreakpointSaysWhichTable) {
  const auto [msg, line] =
      c172_error("alpha_deg = [-180.0, -135.0, -90.0, -60.0, -45.0, -30.0, -20.0, -16.0, 18.0",
                 "alpha_deg = [-180.0, nan, -90.0, -60.0, -45.0, -30.0, -20.0, -16.0, 18.0, 22.0, 30.0, 45.0, 60.0, "
                 "90.0, 135.0, 180.0]",
                 "alpha_deg = [-180.0, nan");
  EXPECT_EQ(msg, std::to_string(line) + ": key 'aero.table.alpha_deg': expected finite numbers (element 1 is nan) "
                 "(in [[aero.table]] 4 of 4: CD over alpha_deg)");
}

}  // namespace
}  // namespace fdmkit
