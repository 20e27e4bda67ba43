#pragma once
// Pieces of the native aerodynamic model that depend on more than the current air data: the
// stall's cut-off angle (flap, hysteresis memory) and ground effect. Pure functions; the formulas
// are in docs/aircraft-format.md ([aero.stall], [aero.ground_effect]).
#include "fdmkit/dynamics/derivatives.hpp"

namespace fdmkit {

// McCormick's induced-drag factor in ground effect, phi = (16 h/b)^2 / (1 + (16 h/b)^2)
// (Aerodynamics, Aeronautics and Flight Mechanics, 2nd ed., 1995, ch. 4); h/b < 0 counts as 0.
double mccormick_induced_drag_factor(double h_over_b);

struct GroundEffectFactors {
  double h_over_b = 1e9;
  double lift = 1.0;  // on the attached lift curve
  double drag = 1.0;  // on the polar's induced drag
};
// The factors at a wing height h over the ground (1 and 1 without [aero.ground_effect]).
GroundEffectFactors ground_effect_factors(const AeroModel& aero, double span, double wing_height);
// The wing's height over the ground plane for the evaluation's attitude, CG and CG height.
double wing_height_agl(const AircraftModel& model, const Evaluation& ev);

// Stall cut-off alpha0 for a flap position, attached flow (memory 0).
double stall_alpha0(const AeroModel& aero, double flap);

// The memory of stall hysteresis (model.layout.aero_memory): 0 attached, 1 separated. It follows, by a
// first-order lag of hysteresis_time_constant, a switch that turns on when |alpha| exceeds alpha0
// and off only when |alpha| falls below alpha0 - hysteresis (a Schmitt trigger: which threshold
// applies is read from the memory itself, m >= 1/2). Without hysteresis it stays 0.
void settle_aero_memory(const AircraftModel& model, State& x);
void aero_memory_rates(const AircraftModel& model, const State& x, const Evaluation& ev,
                       StateDerivative& xdot);

}  // namespace fdmkit
