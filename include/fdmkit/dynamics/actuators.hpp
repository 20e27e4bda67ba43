#pragma once
// Control-surface actuators (their states: model.layout.actuator, docs/aircraft-format.md [controls]). A
// channel without actuator dynamics is at its (clamped) target at once. Trim inputs (elevator_trim_rad,
// aileron_trim_rad, rudder_trim_rad), each clamped to its own limits, are added to their
// surface's command and the sum is clamped to the surface's limits.
#include "fdmkit/dynamics/derivatives.hpp"

namespace fdmkit {

// Time constant of a channel given only a rate limit: the 20.2 rad/s actuator lag of Stevens &
// Lewis's F-16 model. It closes the last rate_limit x tau smoothly instead of switching the rate's
// sign at the target (which chatters under any integrator and has no Jacobian).
inline constexpr double kRateLimitTimeConstant = 1.0 / 20.2;  // s

// What the surfaces, levers and gear actually are: the commands after the actuators.
Controls surface_positions(const AircraftModel& model, const State& x, const Controls& commands);

// The positions of a steady state for `commands` (every actuator at its target); for analyses
// that evaluate a wrench without a state.
Controls settled_surfaces(const AircraftModel& model, const Controls& commands);

void settle_actuators(const AircraftModel& model, const Controls& commands, State& x);

void actuator_rates(const AircraftModel& model, const State& x, const Controls& commands,
                    StateDerivative& xdot);

// The trim input added to a surface's command (elevator, aileron, rudder), or -1.
constexpr int actuator_trim_channel(int c) {
  if (c == int(Control::Elevator)) return int(Control::ElevatorTrim);
  if (c == int(Control::Aileron)) return int(Control::AileronTrim);
  if (c == int(Control::Rudder)) return int(Control::RudderTrim);
  return -1;
}

// What the commands ask of a channel before its limits: the command, plus its trim input (clamped
// to the trim input's own limits) for elevator, aileron and rudder.
double actuator_demand(const AircraftModel& model, const Controls& commands, int channel);
// The actuator's input: the demand clamped to the channel's limits (unclamped only in a model
// copy with enforce_control_limits off: the trim diagnosis).
double actuator_target(const AircraftModel& model, const Controls& commands, int channel);
// True when the demand of the channel is outside its limits (the surface is held at a stop).
bool actuator_saturated(const AircraftModel& model, const Controls& commands, int channel);
// d position / dt of one actuator; a hydraulic loss leaves rate_limit_fraction of its rate limit.
double actuator_rate(const ActuatorSpec& actuator, double position, double target, double rate_limit_fraction = 1.0);

}  // namespace fdmkit
