#pragma once
// The altitudes an aircraft model's own data cover, where the model says: the breakpoints of its
// aerodynamic tables over altitude, of a turbofan's thrust tables, of a piston engine's power
// table over altitude, and of DAVE-ML tables read straight from the altitude input. Outside them
// the tables hold their edge values, so an analysis there extrapolates; `fdmkit perf` warns.
#include <optional>
#include <string>

#include "fdmkit/model/aircraft_model.hpp"

namespace fdmkit::performance {

struct AltitudeDataRange {
  double lo_m = 0, hi_m = 0;  // geometric altitude MSL, the intersection of every source's range
  std::string source;         // the sources that narrow it, e.g. "the DAVE-ML propulsion tables"
};

// Empty when no table of the model depends on altitude (the data hold at any altitude).
std::optional<AltitudeDataRange> altitude_data_range(const AircraftModel& model);

}  // namespace fdmkit::performance
