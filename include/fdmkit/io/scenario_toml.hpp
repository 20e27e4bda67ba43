#pragma once
// The scenario format (TOML, units in every key): see docs/scenario-format.md.
#include <string>

#include <toml++/toml.h>

#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {

// Loads a scenario and the aircraft it names (a path relative to the scenario file). A [trim]
// section is read into Scenario::trim_request, not solved: prepare() (analysis/prepare.hpp) does.
Scenario load_scenario(const std::string& path);
// From a parsed table; `base_dir` resolves relative paths, `file` labels errors. With
// `aircraft` given, that compiled model is used and the table's `aircraft` key is not read (it
// may be absent), so one loaded (or dispersed) model serves many scenarios.
Scenario compile_scenario(const toml::table& table, const std::string& file, const std::string& base_dir,
                          AircraftModelPtr aircraft = nullptr);

}  // namespace fdmkit
