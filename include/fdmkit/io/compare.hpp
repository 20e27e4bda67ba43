#pragma once
// `fdmkit compare`: a run against a reference, channel by channel. Columns are paired by name
// (fdmkit's own names, a built-in table of JSBSim property names and NESC check-case names, or a
// map file), converted to the fdmkit channel's unit, the run interpolated at the reference's
// times inside their overlap, angle differences wrapped, and each channel held to a band
// |run - ref| <= abs + rel |ref|, optionally met within +-time_shift_s. Method: docs/compare.md.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fdmkit/io/csv_table.hpp"

namespace fdmkit {

// A column name known to the built-in table: its fdmkit channel and the conversion of its value
// to that channel's unit, fdmkit = value * scale + offset.
struct BuiltinName {
  std::string name;     // as in the file (JSBSim names without the "/fdm/jsbsim/" prefix)
  std::string channel;  // fdmkit channel
  double scale = 1.0;
  double offset = 0.0;
  std::string source;   // "jsbsim" or "nesc"
};
const std::vector<BuiltinName>& builtin_names();

// A unit name of the map file (reference_unit, run_unit): its factor and offset to SI
// (si = value * to_si + offset) and its dimension, so that only like units convert.
struct UnitDef {
  std::string name;
  std::string dimension;
  double to_si = 1.0;
  double offset = 0.0;
};
const std::vector<UnitDef>& compare_units();
// The unit a column name ends with (alt_msl_m -> m, velocities/vtrue-kts -> kts,
// trueAirspeed_nmi_h -> nmi_h), or nullptr.
const UnitDef* unit_of_name(const std::string& column);
// The period an angle channel's differences are wrapped by: 360 for a name in degrees (_deg,
// -deg), 2 pi in radians (_rad, -rad), 0 for every other channel.
double angle_period_of(const std::string& channel);

// One explicit pair of the map file.
struct ComparePair {
  std::string name;       // the channel's name in the report and the tolerance file
  std::string run;        // run column
  std::string reference;  // reference column
  double reference_scale = 1.0;  // run unit = reference * scale + offset
  double reference_offset = 0.0;
  double period = 0.0;    // angle wrap (0: none)
  int line = 0;           // in the map file
};

struct CompareMap {
  std::string file;
  std::vector<ComparePair> pairs;
  std::string run_time, reference_time;  // time columns, when not the usual names
  std::vector<std::string> exclude;      // channels left out
  bool builtin = true;                   // use the built-in name table
};
CompareMap read_compare_map(const std::string& path);

struct Tolerance {
  double abs = 0.0;           // in the channel's unit
  double rel = 0.0;           // fraction of |reference|
  double time_shift_s = 0.0;  // a sample passes if the band is met within +-time_shift_s
};

struct ToleranceEntry {
  Tolerance tolerance;
  int line = 0;
};

struct ToleranceSet {
  std::string file;
  Tolerance fallback;                              // [default]
  std::map<std::string, ToleranceEntry> channels;  // [channel.NAME]
};
ToleranceSet read_tolerances(const std::string& path);

struct CompareOptions {
  std::optional<double> window_start_s, window_end_s;
  std::vector<std::string> channels;  // compare only these (empty: all paired)
  CompareMap map;
  ToleranceSet tolerances;
  bool keep_series = false;           // fill ChannelResult::series (for plots)
};

struct ChannelSeries {
  std::vector<double> time_s, run, reference, band;
};

struct ChannelResult {
  std::string channel;                // fdmkit name (or the map's name)
  std::string run_column, reference_column;
  std::string matched_by;             // "name", "builtin", "map"
  double reference_scale = 1.0, reference_offset = 0.0;  // reference -> channel unit
  double run_scale = 1.0, run_offset = 0.0;              // run -> channel unit
  double period = 0.0;
  Tolerance tolerance;
  std::string tolerance_from;         // "channel", "default"
  int samples = 0;                    // compared
  int gaps = 0;                       // reference times skipped for an empty cell
  double max_abs_diff = 0.0, max_abs_diff_time_s = 0.0;
  double rms_diff = 0.0;
  double mean_diff = 0.0;             // run - reference
  // max over samples of (distance - band): > 0 is the worst excess over the band, <= 0 the
  // closest approach to its edge. With a time shift the distance is the smallest within +-dt.
  double worst_excess = 0.0, worst_time_s = 0.0;
  double worst_run = 0.0, worst_reference = 0.0, worst_band = 0.0;
  int outside = 0;                    // samples outside the band
  bool pass = true;
  ChannelSeries series;
};

struct CompareResult {
  std::string run_file, reference_file;
  std::string run_time_column, reference_time_column;
  double start_s = 0.0, end_s = 0.0;  // compared interval (overlap within the window)
  std::vector<ChannelResult> channels;
  std::vector<std::string> run_unpaired, reference_unpaired;
  std::vector<std::string> tolerances_unused;  // channels of the tolerance file not compared
  bool pass = true;
  int failed() const;
};

// Throws ModelError (bad input: no time column, non-increasing time, no common channel, no
// overlap, an unknown channel in the tolerances or the map's exclusions).
CompareResult compare_tables(const CsvTable& run, const CsvTable& reference, const CompareOptions& opt);
CompareResult compare_files(const std::string& run_csv, const std::string& reference_csv, const CompareOptions& opt);

}  // namespace fdmkit
