#pragma once
// Mass, centre of mass and inertia of the moment: the fuel of each tank is a state (layout.tank +
// tank, kg). Tanks, point masses and the empty aircraft are described in docs/aircraft-format.md.
#include <vector>

#include "fdmkit/dynamics/derivatives.hpp"

namespace fdmkit {

// Mass properties for the fuel in the state: the model's (taken at the tanks' initial fuel)
// corrected by the fuel burnt since. Exactly the model's when no tank has changed (and always for
// an aircraft without tanks). A slot a step left below zero counts as empty. Allocation-free.
MassProperties mass_properties(const AircraftModel& model, const State& x);

// The mass properties built from their parts: the empty aircraft (model.empty_mass), the point
// masses and `fuel_kg` in each tank. Load time and a scenario's fuel override use it.
MassProperties loaded_mass_properties(const AircraftModel& model, const std::vector<double>& fuel_kg);

// A JSBSim aircraft's (FGMassBalance): the empty aircraft, the point masses at the weights held in
// props (inertia/pointmass-weight-lbs[i]) and each tank's contents (propulsion/tank[i]/contents-lbs)
// at its location (moving toward its drain location as it empties), with the tank's own inertia.
// mass_properties() takes this branch for a JSBSim aircraft. Allocation-free.
MassProperties jsbsim_mass_properties(const AircraftModel& model, const double* props);

// Time derivative of the inertia about the moving centre of mass (body axes) when the tanks
// change at `tank_rate_kgps` (one per tank); `mp` are the mass properties of the same instant.
Mat3 inertia_rate(const AircraftModel& model, const MassProperties& mp, const double* tank_rate_kgps);

// How the engines' fuel flows drain the tanks: each engine draws from the non-empty tanks that
// feed it with the lowest priority number, shared in proportion to their capacities. A flow no
// tank can supply is not drawn (rates are never positive, fuel never goes below zero). Writes one
// rate per tank into `rate_kgps`.
void tank_drain_rates(const AircraftModel& model, const State& x, const double* engine_fuel_flow_kgps,
                      double* rate_kgps);

// Whether the tanks that feed engine `engine` still hold fuel. An engine no tank feeds (and every
// engine of an aircraft without tanks) always has fuel: electric motors, or the old behaviour.
bool engine_has_fuel(const AircraftModel& model, const State& x, int engine);

// Every tank to its initial fuel (the model's tanks[i].initial).
void initialize_fuel(const AircraftModel& model, State& x);

// Tanks drain by the engines' fuel flow (Evaluation::tank_rate_kgps, from evaluate()).
void fuel_rates(const AircraftModel& model, const State& x, const Evaluation& ev,
                StateDerivative& xdot);

// After an integration step from `before` to `x`: every tank within [0, its fuel before the step].
// The rates stop at empty and are never positive, but an integrator does not see that: a stage of
// RK4 can overshoot the instant a tank runs dry, and a multistep method (Adams-Bashforth) carries
// the old drain in its history past it and would put fuel back into an empty tank.
void clamp_fuel(const AircraftModel& model, const State& before, State& x);

// Total fuel on board, kg.
double total_fuel(const AircraftModel& model, const State& x);

}  // namespace fdmkit
