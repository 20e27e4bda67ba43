#pragma once
// The environment of a run: Earth and gravity, atmosphere, wind. Small value types chosen when the
// scenario loads; read-only during the run (the turbulence filters are the Simulation's).
#include "fdmkit/env/atmosphere.hpp"
#include "fdmkit/env/earth.hpp"
#include "fdmkit/env/wind_field.hpp"

namespace fdmkit {

struct Environment {
  EarthModel earth;
  Atmosphere atmosphere;
  WindField wind;  // steady wind, shear, gusts, tables; its turbulence spec drives the Simulation
  // Height of the ground plane above the ellipsoid (MSL), m: where the landing gear touches down.
  // A Simulation copies Scenario::ground_alt_msl here.
  double ground_alt_msl = 0.0;
};

}  // namespace fdmkit
