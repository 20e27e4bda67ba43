#include "fdmkit/analysis/plausibility.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "fdmkit/dynamics/actuators.hpp"
#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/env/atmosphere.hpp"

namespace fdmkit {
namespace {

// Moment coefficients (Cl, Cm, Cn about the CG, body axes) at alpha, beta and non-dimensional
// body rates (p b/2V, q c/2V, r b/2V).
struct MomentCoefficients {
  double cl = 0, cm = 0, cn = 0;
};

MomentCoefficients moments(const AircraftModel& model, const AtmosphereSample& atm, double V, double mach,
                           double alt_m, double alpha, double beta, const Vec3& rate_hat) {
  const auto& ref = model.reference;
  AirData air;
  air.tas = V;
  air.alpha = alpha;
  air.beta = beta;
  air.mach = mach;
  air.qbar = 0.5 * atm.density * V * V;
  air.v_AB_B = V * Vec3(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
  const double b = ref.span > 0 ? ref.span : 1.0, c = ref.chord > 0 ? ref.chord : 1.0;
  air.w_AB_B = Vec3(rate_hat.x() * 2 * V / b, rate_hat.y() * 2 * V / c, rate_hat.z() * 2 * V / b);
  Workspace ws;
  Evaluation ev;
  aero_wrench(model, air, alt_m, atm.density, 0.0, settled_surfaces(model, Controls{}), ws, ev);
  const double qS = air.qbar * ref.area;
  return {ev.m_aero_B.x() / (qS * b), ev.m_aero_B.y() / (qS * c), ev.m_aero_B.z() / (qS * b)};
}

std::string num(double v) { return fmt::format("{:.4g}", v); }

}  // namespace

PlausibilityReport check_plausibility(const AircraftModel& model, double alpha, double mach, double alt_m) {
  PlausibilityReport rep;
  rep.statics = static_derivatives(model, alpha, mach, alt_m);
  auto warn = [&](const char* q, std::string msg) { rep.warnings.push_back({q, std::move(msg)}); };
  const auto& sd = rep.statics;
  if (sd.valid && (sd.static_margin < kStaticMarginLow || sd.static_margin > kStaticMarginHigh))
    warn("static_margin", fmt::format("static margin -Cm_alpha / CL_alpha = {} chords (Cm_alpha {} /rad, CL_alpha {} "
                                      "/rad) is outside the plausible {} to {}: a value per deg given per rad, or "
                                      "the reverse?", num(sd.static_margin), num(sd.cm_alpha), num(sd.cl_alpha),
                                      kStaticMarginLow, kStaticMarginHigh));

  const AtmosphereSample atm = Atmosphere().at_geometric(alt_m);
  const double V = mach * atm.sound_speed, h = 1e-4;
  if (model.reference.area > 0) {
    auto at = [&](double beta, Vec3 rate) { return moments(model, atm, V, mach, alt_m, alpha, beta, rate); };
    const MomentCoefficients p = at(0, {h, 0, 0}), pm = at(0, {-h, 0, 0});
    const MomentCoefficients q = at(0, {0, h, 0}), qm = at(0, {0, -h, 0});
    const MomentCoefficients r = at(0, {0, 0, h}), rm = at(0, {0, 0, -h});
    const MomentCoefficients b = at(h, Vec3::Zero()), bm = at(-h, Vec3::Zero());
    rep.cl_p = (p.cl - pm.cl) / (2 * h);
    rep.cm_q = (q.cm - qm.cm) / (2 * h);
    rep.cn_r = (r.cn - rm.cn) / (2 * h);
    rep.cn_beta = (b.cn - bm.cn) / (2 * h);
    constexpr double kTiny = 1e-9;
    const bool chord = model.reference.chord > 0, span = model.reference.span > 0;
    if (chord && rep.cm_q > kTiny)
      warn("Cm_q", fmt::format("pitch damping Cm_q = {} /rad is positive: the pitch rate would feed itself "
                               "(damping derivatives are negative)", num(rep.cm_q)));
    if (span && rep.cl_p > kTiny)
      warn("Cl_p", fmt::format("roll damping Cl_p = {} /rad is positive: the roll rate would feed itself "
                               "(damping derivatives are negative)", num(rep.cl_p)));
    if (span && rep.cn_r > kTiny)
      warn("Cn_r", fmt::format("yaw damping Cn_r = {} /rad is positive: the yaw rate would feed itself "
                               "(damping derivatives are negative)", num(rep.cn_r)));
    if (span && rep.cn_beta < -kTiny)
      warn("Cn_beta", fmt::format("Cn_beta = {} /rad is negative: the aircraft is directionally unstable "
                                  "(weathercock stability needs Cn_beta > 0)", num(rep.cn_beta)));
  }

  const bool dave_thrust = model.daveml && model.daveml->propulsion;
  const bool jsbsim_thrust = model.jsbsim && !model.jsbsim->propulsion.engines.empty();  // a JSBSim <propulsion>
  if (model.engines.empty() && !dave_thrust && !jsbsim_thrust && sd.valid)  // an aeroplane (it has a lift slope)
    warn("engine", "no [[engine]] and no DAVE-ML propulsion: the model has no thrust (if this is not a glider "
                   "or a projectile, was the file cut off?)");

  const Mat3& I = model.mass.inertia_B;
  const double ixx = I(0, 0), iyy = I(1, 1), izz = I(2, 2);
  if (izz < (1.0 - 1e-9) * std::max(ixx, iyy))
    warn("inertia", fmt::format("Izz {} kg m^2 is smaller than {} {} kg m^2: an aeroplane's yaw inertia is its largest "
                                "(about Ixx + Iyy); are the axes swapped?", num(izz), ixx > iyy ? "Ixx" : "Iyy",
                                num(std::max(ixx, iyy))));
  return rep;
}

}  // namespace fdmkit
