#pragma once
// The files `fdmkit perf` reads (docs/performance.md), each into the types the performance
// analyses compute with (analysis/performance): a parameter set (route 1b, the keys in
// docs/performance_parameters.md), an aircraft file with its optional [performance] section
// (route 1a), and a point-mass scenario. Bad input throws ModelError with the file, the line,
// the key and what was expected.
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "fdmkit/analysis/performance/aircraft_performance.hpp"
#include "fdmkit/analysis/performance/performance_model.hpp"
#include "fdmkit/analysis/performance/point_mass_scenario.hpp"
#include "fdmkit/analysis/performance/report.hpp"

namespace fdmkit::performance {

// Route (1b): a performance model from a short TOML parameter set (aircraft/perf/*.toml).
// Every key carries its unit; unknown keys, wrong types and bad values are refused.
PerformanceModel load_performance_model(const std::string& path);
// Parses TOML text; `source_name` is used in error messages (a path or "<input>").
PerformanceModel parse_performance_model(std::string_view toml_text, const std::string& source_name);

// Reads the optional [performance] section (unit-suffixed keys; unknown keys rejected).
AircraftPerformanceOptions read_performance_section(const toml::table& aircraft_file,
                                                    const std::string& file);
// Loads an aircraft file (TOML or DAVE-ML-backed TOML) with its [performance] section.
AircraftPerformance load_aircraft_performance(const std::string& path, const Atmosphere& atm = Atmosphere());

// A parameter set (weight_n at the top level) or an aircraft file ([mass], [daveml], [aero] ...)?
// Throws ModelError when it is neither.
enum class PerformanceFileKind { parameter_set, aircraft };
PerformanceFileKind performance_file_kind(const toml::table& t, const std::string& file);

// Reads a parameter set or an aircraft file (performance_file_kind tells which).
PerformanceSource load_performance_source(const std::string& path, double temperature_offset_k = 0);

// A point-mass scenario (`fdmkit perf simulate`).
PointMassScenario load_point_mass_scenario(const std::string& path);
// Is this TOML table a point-mass scenario (model = "point_mass")?
bool is_point_mass_scenario(const toml::table& t);

}  // namespace fdmkit::performance
