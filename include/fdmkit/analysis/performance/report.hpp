#pragma once
// The results of `fdmkit perf KIND ... --json`, built once for the command and for Python's
// fdmkit.perf: one JSON object per kind with unit-suffixed keys (the keys perf_plots.py reads).
// Kinds: thrust-curve, power-curve, stall, ld, range, endurance, glide, turn, pullup, vn, climb,
// ceiling. The model comes from a parameter set (route 1b) or a full aircraft model (route 1a);
// load_performance_source (io/performance_toml.hpp) reads either, and the report says which in
// model.from_aircraft.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fdmkit/analysis/performance/aircraft_performance.hpp"
#include "fdmkit/analysis/performance/performance_model.hpp"
#include "fdmkit/analysis/performance/point_mass_scenario.hpp"

namespace fdmkit::performance {

// NaN (or the defaults below) means "not given": each kind then uses its default.
struct ReportOptions {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  std::string file;                 // the model file as the user named it (recorded under "model")
  double weight_n = kUnset;         // default: the gross weight
  double alt_m = kUnset;            // default 0 (range, endurance: the file's cruise_altitude_m)
  double temperature_offset_k = 0;  // sea-level temperature offset from the standard day
  int points = 200;                 // speeds in each curve
  double tas_mps = kUnset;          // thrust-/power-curve, turn: also report this speed;
                                    // range/endurance constant-speed: the speed held
  double max_alt_m = kUnset;        // stall: top of the altitude sweep (12000);
                                    // ceiling: highest altitude searched (30000)
  std::string schedule = "constant-cl";  // range, endurance: constant-cl or constant-speed
  double cl = kUnset;               // range, endurance: the CL held (default best range/endurance)
  double dt_s = 60.0;               // range, endurance: integration step
  double fuel_kg = 0.0;             // range, endurance: fuel burned (0: all)
  double height_m = 1000.0;         // glide: height above alt_m
  double bank_deg = kUnset;         // turn: bank angle (default 60 deg, n = 2)
  double load_factor = kUnset;      // turn (> 1); pullup (default: the positive limit)
  double push_load_factor = kUnset; // pullup: push-over load factor (default: the negative limit)
  // Overrides of the file's limits (both routes). A new V_C also raises V_D to 1.25 V_C when
  // V_D is not given and would fall below it.
  double limit_load_factor_positive = kUnset;
  double limit_load_factor_negative = kUnset;
  double max_speed_mps = kUnset;       // V_C, TAS
  double max_dive_speed_mps = kUnset;  // V_D, TAS
};

// A performance model with what route (1a) took from the aircraft model. An aircraft model's
// hooks are built in one atmosphere, so its temperature offset is fixed at load time and a
// report asking for another one is refused.
struct PerformanceSource {
  PerformanceModel model;
  std::optional<AircraftPerformanceInfo> aircraft;  // route (1a) only
  double temperature_offset_k = 0;                  // the atmosphere the aircraft hooks use
};

PerformanceSource performance_source(PerformanceModel model);  // a parameter set already read

const std::vector<std::string>& report_kinds();

// Throws fdmkit::ModelError for an unknown kind or a bad option (naming the option), an altitude
// outside the US 1976 atmosphere (-5 .. 86 km: alt_m, max_alt_m, the glide's top alt_m + height_m,
// the file's cruise_altitude_m), and what the analyses throw (a model without an engine for range,
// endurance and ceiling ...). "warnings" lists the altitudes outside the aircraft's own data
// (AircraftPerformanceInfo::data_altitude), where its tables hold their edge values.
nlohmann::json report(const std::string& kind, const PerformanceSource& source, const ReportOptions& opt);
nlohmann::json report(const std::string& kind, const PerformanceModel& model, const ReportOptions& opt);

// Throws the ModelError of `fdmkit atmosphere` (same text) when alt_m is outside the US 1976 range.
void check_altitude_in_atmosphere(double alt_m, const std::string& key, const std::string& file = "");

// What route (1a) took from the aircraft model (the report's model.from_aircraft) and the same
// as text: the lines `fdmkit perf` prints before its tables.
nlohmann::json aircraft_json(const AircraftPerformanceInfo& info);
std::string aircraft_preamble(const AircraftPerformanceInfo& info);

// `fdmkit perf simulate --json`: a point-mass scenario's summary and history (at most about 2000
// rows). `csv` is the file the history was written to ("" if none), recorded under "csv".
nlohmann::json simulation_report(const PointMassScenario& scenario, const PointMassScenarioRun& run,
                                 const std::string& csv);

}  // namespace fdmkit::performance
