#pragma once
// Lift-curve slope, pitch stiffness and the static margin of a model, by central differences of
// the aerodynamic wrench about the CG (so tables, derivatives and reference-point offsets all count).
// Static margin, one definition throughout fdmkit (check, stability, Python, the plot): the
// textbook's K_n = h_n - h = -dCm/dCL at the analysis point, elevator fixed, i.e.
// -Cm_alpha / CL_alpha; the neutral point is x_np = x_cg - K_n c. (The CG at which Cm_alpha
// vanishes exactly lies at -Cm_alpha / CN_alpha, CN_alpha = CL_alpha + CD at alpha = 0, because
// moving the moment reference adds the normal force's moment: the two differ by the drag's share
// of CN_alpha and its rotation by alpha: 0.02 % for the Aerosonde at alpha 0, 0.4 % at its
// 25 m/s trim, 2.9 deg; cn_alpha is reported so a user can form it.)
#include "fdmkit/model/aircraft_model.hpp"

namespace fdmkit {

struct StaticDerivatives {
  double cl_alpha = 0.0;       // per rad
  double cm_alpha = 0.0;       // per rad, about the CG
  double cn_alpha = 0.0;       // per rad, normal force (body -Z) coefficient
  double static_margin = 0.0;  // fraction of the chord, -Cm_alpha / CL_alpha = -dCm/dCL
  double neutral_point_x_m = 0.0;  // body x of the stick-fixed neutral point, x_cg - K_n c
  bool valid = false;          // false when CL_alpha ~ 0 or the chord is 0
};

StaticDerivatives static_derivatives(const AircraftModel& model, double alpha_rad = 0.0,
                                     double mach = 0.2, double alt_m = 0.0);

}  // namespace fdmkit
