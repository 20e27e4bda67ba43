#pragma once
// The point-mass aircraft in the vertical plane, for climbs, descents and accelerations:
//   m dV/dt       = T - D - m g sin(gamma)       (thrust along the flight path)
//   m V dgamma/dt = L - m g cos(gamma)
//   dx/dt = V cos(gamma),  dh/dt = V sin(gamma),  dm/dt = -fuel flow(T, V, h)
// with L = q S CL, D = q S CD(CL), flat Earth, still air, g = 9.80665 m/s^2. The controls are
// thrust and CL (cl_from_alpha converts an angle of attack). Once the mass reaches the
// zero-fuel mass the engine has no fuel: thrust and fuel flow are zero (a model without a fuel
// consumption, such as an electric aircraft, keeps its thrust).
#include <functional>
#include <vector>

#include "fdmkit/analysis/performance/performance_model.hpp"

namespace fdmkit::performance {

struct PointMassState {
  double v = 0;      // true airspeed, m/s
  double gamma = 0;  // flight-path angle, rad, positive up
  double x = 0;      // horizontal distance, m
  double h = 0;      // geometric altitude, m
  double mass = 0;   // kg
};

struct PointMassDerivative {
  double v_dot = 0, gamma_dot = 0, x_dot = 0, h_dot = 0, mass_dot = 0;
};

struct PointMassControls {
  double thrust_n = 0;
  double cl = 0;
};

// CL = a (alpha - alpha_zero_lift), a the model's lift-curve slope.
double cl_from_alpha(const PerformanceModel& m, double alpha_rad, double alpha_zero_lift_rad = 0);

// Pure: no state, no allocation.
PointMassDerivative point_mass_derivatives(const PerformanceModel& m, const Atmosphere& atm,
                                           const PointMassState& x, const PointMassControls& u);

// One classical fourth-order Runge-Kutta step with the controls held over the step.
PointMassState point_mass_rk4_step(const PerformanceModel& m, const Atmosphere& atm,
                                   const PointMassState& x, const PointMassControls& u,
                                   double dt_s);

using PointMassControlLaw = std::function<PointMassControls(double t_s, const PointMassState& x)>;

struct PointMassSample {
  double t_s = 0;
  PointMassState x;
  PointMassControls u;
};

struct PointMassRun {
  std::vector<PointMassSample> samples;
  bool reached_ground = false;  // stopped at ground_alt_m (the last step is shortened to it)
};

// Fixed-step RK4 from x0 until t_end_s or the ground; time is step count * dt_s.
PointMassRun simulate_point_mass(const PerformanceModel& m, const Atmosphere& atm,
                                 const PointMassState& x0, const PointMassControlLaw& law,
                                 double dt_s, double t_end_s, double ground_alt_m = -1e9,
                                 int record_every = 1);

}  // namespace fdmkit::performance
