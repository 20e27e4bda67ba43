#include "fdmkit/analysis/static_derivatives.hpp"

#include <cmath>

#include "fdmkit/dynamics/actuators.hpp"
#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/dynamics/jsbsim_eval.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/env/atmosphere.hpp"

namespace fdmkit {

StaticDerivatives static_derivatives(const AircraftModel& model, double alpha, double mach, double alt_m) {
  const AtmosphereSample atm = Atmosphere().at_geometric(alt_m);
  const double V = mach * atm.sound_speed;
  const double qS = 0.5 * atm.density * V * V * model.reference.area;
  auto at = [&](double a, double& cl, double& cm, double& cn) {
    AirData air;
    air.tas = V;
    air.alpha = a;
    air.mach = mach;
    air.qbar = 0.5 * atm.density * V * V;
    air.v_AB_B = Vec3(V * std::cos(a), 0.0, V * std::sin(a));
    Controls u;
    Workspace ws;
    Evaluation ev;
    if (model.jsbsim) {
      // A JSBSim aircraft: its aerodynamics tape at this instant, the controls at their defaults.
      State x(model.layout);
      initialize_substates(model, x);
      ev.size_for(model);
      ev.air = air;
      ev.atmosphere = atm;
      ev.geodetic.alt = alt_m;
      ev.height_agl = alt_m;
      const Environment env;  // the default Earth: only the aerodynamics are read
      jsbsim_wrench(model, env, x, 0.0, 0.0, ws, ev);
    } else {
      aero_wrench(model, air, alt_m, atm.density, 0.0, settled_surfaces(model, u), ws, ev);
    }
    // CL from the force too, so body-axis CX/CZ models count: lift is -Z_stability.
    const Vec3& F = ev.f_aero_B;
    cl = (F.x() * std::sin(a) - F.z() * std::cos(a)) / qS;
    cn = -F.z() / qS;
    cm = (model.reference.chord > 0.0) ? ev.m_aero_B.y() / (qS * model.reference.chord) : 0.0;
  };
  const double h = 1e-4;
  double clp, cmp, cnp, clm, cmm, cnm;
  at(alpha + h, clp, cmp, cnp);
  at(alpha - h, clm, cmm, cnm);
  StaticDerivatives d;
  d.cl_alpha = (clp - clm) / (2 * h);
  d.cm_alpha = (cmp - cmm) / (2 * h);
  d.cn_alpha = (cnp - cnm) / (2 * h);
  d.valid = std::abs(d.cl_alpha) > 1e-9 && model.reference.chord > 0.0;
  if (d.valid) {
    d.static_margin = -d.cm_alpha / d.cl_alpha;  // -dCm/dCL, elevator fixed
    d.neutral_point_x_m = model.mass.cg_B.x() - d.static_margin * model.reference.chord;
  }
  return d;
}

}  // namespace fdmkit
