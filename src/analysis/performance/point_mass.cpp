#include "fdmkit/analysis/performance/point_mass.hpp"

#include <cmath>

#include "fdmkit/io/error.hpp"
#include "fdmkit/math/units.hpp"
#include "numeric.hpp"

namespace fdmkit::performance {
namespace {

constexpr double g0 = units::kStandardGravity;

PointMassState add(const PointMassState& x, const PointMassDerivative& d, double dt) {
  return {x.v + dt * d.v_dot, x.gamma + dt * d.gamma_dot, x.x + dt * d.x_dot, x.h + dt * d.h_dot,
          x.mass + dt * d.mass_dot};
}

}  // namespace

double cl_from_alpha(const PerformanceModel& m, double alpha_rad, double alpha_zero_lift_rad) {
  return m.lift_curve_slope_per_rad * (alpha_rad - alpha_zero_lift_rad);
}

PointMassDerivative point_mass_derivatives(const PerformanceModel& m, const Atmosphere& atm,
                                           const PointMassState& x, const PointMassControls& u) {
  const AtmosphereSample air = atm.at_geometric(x.h);
  const double qs = 0.5 * air.density * x.v * x.v * m.wing_area_m2;
  const double lift = qs * u.cl;
  const double drag = qs * m.drag_coefficient(u.cl, x.v, x.h);
  // An engine without a fuel consumption (electric, or none given) never runs dry.
  const bool fuel_left = !m.has_fuel_consumption() || x.mass * g0 > m.zero_fuel_weight_n();
  const double thrust = fuel_left ? u.thrust_n : 0.0;
  PointMassDerivative d;
  d.v_dot = (thrust - drag) / x.mass - g0 * std::sin(x.gamma);
  d.gamma_dot = (lift / x.mass - g0 * std::cos(x.gamma)) / x.v;
  d.x_dot = x.v * std::cos(x.gamma);
  d.h_dot = x.v * std::sin(x.gamma);
  d.mass_dot = fuel_left && thrust > 0 && m.has_fuel_consumption()
                   ? -m.fuel_flow_kgps(thrust, x.v, x.h, air.density) : 0.0;
  return d;
}

PointMassState point_mass_rk4_step(const PerformanceModel& m, const Atmosphere& atm,
                                   const PointMassState& x, const PointMassControls& u,
                                   double dt) {
  const PointMassDerivative k1 = point_mass_derivatives(m, atm, x, u);
  const PointMassDerivative k2 = point_mass_derivatives(m, atm, add(x, k1, 0.5 * dt), u);
  const PointMassDerivative k3 = point_mass_derivatives(m, atm, add(x, k2, 0.5 * dt), u);
  const PointMassDerivative k4 = point_mass_derivatives(m, atm, add(x, k3, dt), u);
  PointMassDerivative s;
  s.v_dot = k1.v_dot + 2 * k2.v_dot + 2 * k3.v_dot + k4.v_dot;
  s.gamma_dot = k1.gamma_dot + 2 * k2.gamma_dot + 2 * k3.gamma_dot + k4.gamma_dot;
  s.x_dot = k1.x_dot + 2 * k2.x_dot + 2 * k3.x_dot + k4.x_dot;
  s.h_dot = k1.h_dot + 2 * k2.h_dot + 2 * k3.h_dot + k4.h_dot;
  s.mass_dot = k1.mass_dot + 2 * k2.mass_dot + 2 * k3.mass_dot + k4.mass_dot;
  return add(x, s, dt / 6.0);
}

PointMassRun simulate_point_mass(const PerformanceModel& m, const Atmosphere& atm,
                                 const PointMassState& x0, const PointMassControlLaw& law,
                                 double dt, double t_end_s, double ground_alt_m,
                                 int record_every) {
  if (!(dt > 0)) throw ModelError("", 0, "dt_s", "expected a time step > 0 s");
  if (!(x0.v > 0) || !(x0.mass > 0))
    throw ModelError("", 0, "initial_state", "expected speed > 0 and mass > 0");
  PointMassRun run;
  const long long n = static_cast<long long>(std::ceil(t_end_s / dt - 1e-9));
  const int every = record_every > 0 ? record_every : 1;
  PointMassState x = x0;
  PointMassControls u = law(0.0, x);
  run.samples.push_back({0.0, x, u});
  for (long long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    u = law(t, x);
    const PointMassState next = point_mass_rk4_step(m, atm, x, u, dt);
    if (!(next.v > 0) || !std::isfinite(next.gamma)) {  // tail slide: out of this model
      if (run.samples.back().t_s != t) run.samples.push_back({t, x, u});
      break;
    }
    if (next.h < ground_alt_m) {
      const double h = detail::bisect(
          [&](double s) { return point_mass_rk4_step(m, atm, x, u, s).h - ground_alt_m; }, 0.0, dt);
      x = point_mass_rk4_step(m, atm, x, u, h);
      run.samples.push_back({t + h, x, u});
      run.reached_ground = true;
      return run;
    }
    x = next;
    if ((k + 1) % every == 0 || k + 1 == n)
      run.samples.push_back({static_cast<double>(k + 1) * dt, x, u});
  }
  return run;
}

}  // namespace fdmkit::performance
