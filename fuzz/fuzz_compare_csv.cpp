// Fuzzes the CSV reader of `fdmkit compare` and the comparison itself: text -> parse_csv_table
// -> compare_tables of the table against itself, with and without a time-shift band. Bad input
// may only be rejected with a ModelError naming the file; a table compared with itself must
// differ by nothing in every channel.
#include <cmath>
#include <cstdint>
#include <string>

#include "fdmkit/io/compare.hpp"
#include "fdmkit/io/csv_table.hpp"
#include "fuzz_common.hpp"

using namespace fdmkit;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = "fuzz_input.csv";
  CsvTable t;
  try {
    t = parse_csv_table(std::string(fuzz::as_text(data, size)), file);
  } catch (const ModelError& e) {
    fuzz::check_error(e, file);
    return 0;
  }
  for (const double shift : {0.0, 0.25}) {
    CompareOptions opt;
    opt.tolerances.fallback.time_shift_s = shift;
    try {
      const CompareResult r = compare_tables(t, t, opt);
      for (const ChannelResult& c : r.channels) {
        if (c.max_abs_diff != 0.0 || !(c.rms_diff == 0.0)) fuzz::invariant_broken("a table differs from itself");
        if (c.samples > 0 && !c.pass) fuzz::invariant_broken("a table is outside a zero band about itself");
      }
    } catch (const ModelError&) {
      // No time column, no channel, one row, non-increasing time: refused, named by the table's
      // file or by the option (an empty map file name).
    }
  }
  return 0;
}
