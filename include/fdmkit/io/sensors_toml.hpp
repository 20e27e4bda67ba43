#pragma once
// The [sensors] section of a scenario file -> SensorSpec. Keys (each with its unit) are listed in
// docs/dead-reckoning.md; unknown keys are rejected; errors name the file, line and key.
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/nav/sensor_spec.hpp"

namespace fdmkit {

SensorSpec parse_sensors(TomlSection& sec);

}  // namespace fdmkit
