#pragma once
// Plausibility of a valid aircraft model: values compile() accepts but a real aeroplane would not
// have, each a warning (`fdmkit check` prints them and lists them under "warnings" in --json).
// Derivatives are taken by central differences of the aerodynamic wrench about the CG at the
// check's point (alpha 0, Mach 0.2, sea level), so tables and DAVE-ML models count too:
//  - static margin -dCm/dCL outside -0.1 .. 0.6 chords (a per-deg value written as per-rad, or
//    the reverse, lands far outside);
//  - damping derivatives Cm_q, Cl_p, Cn_r > 0 (each rate non-dimensional: q c/2V, p b/2V, r b/2V);
//  - directional stability Cn_beta < 0;
//  - no engine (a file cut off after its aerodynamics still compiles);
//  - inertias out of an aeroplane's order: Izz (about Ixx + Iyy for a flat mass distribution)
//    smaller than Ixx or Iyy. (Wildly different inertias cannot pass compile()'s triangle
//    inequality unless the body is a rod, so no ratio test beyond this one.)
#include <string>
#include <vector>

#include "fdmkit/analysis/static_derivatives.hpp"

namespace fdmkit {

struct PlausibilityWarning {
  std::string quantity;  // e.g. "Cm_q", "static_margin", "engine", "inertia"
  std::string message;
};

struct PlausibilityReport {
  StaticDerivatives statics;
  double cm_q = 0.0, cl_p = 0.0, cn_r = 0.0, cn_beta = 0.0;  // per rad (rates non-dimensional)
  std::vector<PlausibilityWarning> warnings;
};

// Plausible static-margin band, chords.
inline constexpr double kStaticMarginLow = -0.1, kStaticMarginHigh = 0.6;

PlausibilityReport check_plausibility(const AircraftModel& model, double alpha_rad = 0.0, double mach = 0.2,
                                      double alt_m = 0.0);

}  // namespace fdmkit
