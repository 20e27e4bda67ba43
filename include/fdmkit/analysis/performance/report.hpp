#pragma once
// The results of `fdmkit perf KIND ... --json`, built once for the command and for Python's
// fdmkit.perf: one JSON object per kind with unit-suffixed keys (the keys perf_plots.py reads).
// Kinds: thrust-curve, power-curve, stall, ld, range, endurance, glide, turn, pullup, vn, climb,
// ceiling.
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fdmkit/analysis/performance/performance_model.hpp"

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
};

const std::vector<std::string>& report_kinds();

// Throws fdmkit::ModelError for an unknown kind or a bad option (naming the option), and what the
// analyses throw (a model without an engine for range, endurance and ceiling ...).
nlohmann::json report(const std::string& kind, const PerformanceModel& model, const ReportOptions& opt);

}  // namespace fdmkit::performance
