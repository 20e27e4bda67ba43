#pragma once
// `fdmkit stability` and Python's fdmkit.stability share this: the reference speed (given, or
// level flight at CL 0.4, 0.6 CL max if lower), the analysis on a flat Earth in the standard
// atmosphere, and the JSON object the command prints with --json (unit-suffixed keys).
#include <string>

#include <nlohmann/json.hpp>

#include "fdmkit/analysis/stability.hpp"

namespace fdmkit {

struct StabilityRun {
  double tas_mps = 0.0, alt_m = 0.0;
  std::string speed_note;  // "given" or how the speed was chosen
  StabilityReport report;
};

// tas_mps NaN: the default speed above. Throws ModelError for a speed <= 0, TrimError when the
// reference condition does not trim.
StabilityRun run_stability(const AircraftModel& model, double tas_mps, double alt_m,
                           const StabilityOptions& opt = {});

// `aircraft_file` is recorded as given (the command's argument).
nlohmann::json stability_json(const AircraftModel& model, const StabilityRun& run, const std::string& aircraft_file);

}  // namespace fdmkit
