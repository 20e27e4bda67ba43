#pragma once
// Scenario text for the Aerosonde in straight and level flight at 25 m/s, 300 m, on a flat Earth
// (g = 9.81), output at every 10 ms step, with a [sensors] section and optional extra sections:
// the flights of the dead-reckoning and real-time tests. The [trim] section only makes the flight
// steady; no test result is compared with the trim.
#include <string>

#include "support/bundled_files.hpp"

namespace fdmkit::testing {

struct AerosondeFlight {
  double duration_s = 45.0;
  std::string sensors;  // body of [sensors] ("" = the section with no errors)
  std::string extra;    // more TOML (e.g. [[input]] or [wind]) appended at the end
  std::string csv;      // [output] file
  double rate_hz = 100.0;
  std::string columns;  // [output] columns as a TOML array ("" = all)
};

inline std::string aerosonde_scenario(const AerosondeFlight& f) {
  return "name = \"test flight\"\n"
         "aircraft = \"" + source_dir() + "/aircraft/aerosonde.toml\"\n"
         "duration_s = " + std::to_string(f.duration_s) + "\n"
         "dt_s = 0.01\n"
         "integrator = \"rk4\"\n"
         "[environment]\nearth = \"flat\"\ngravity = \"constant\"\ngravity_mps2 = 9.81\n"
         "[initial]\nlat_deg = 40.0\nlon_deg = -111.0\nalt_msl_m = 300.0\npsi_deg = 0.0\n"
         "[trim]\nkind = \"straight_level\"\ntas_mps = 25.0\n"
         "[output]\nfile = \"" + f.csv + "\"\nrate_hz = " + std::to_string(f.rate_hz) + "\n" +
         (f.columns.empty() ? std::string() : "columns = " + f.columns + "\n") +
         "[sensors]\n" + f.sensors + "\n" + f.extra + "\n";
}

}  // namespace fdmkit::testing
