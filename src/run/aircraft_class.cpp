#include "fdmkit/run/aircraft_class.hpp"

namespace fdmkit {

const char* aircraft_class(const AircraftModel& m) {
  const double mass_kg = m.mass.mass, span_m = m.reference.span;
  if (span_m < 1.0) return "sphere";
  if (mass_kg < 150.0) return "uav";
  if (mass_kg <= 5700.0) return "light";
  if (mass_kg < 30000.0 && span_m < 20.0) return "fighter";
  return "airliner";
}

}  // namespace fdmkit
