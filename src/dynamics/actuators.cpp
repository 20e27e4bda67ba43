// Control-surface actuators: each channel with a time constant or a rate limit has its position in
// the state (layout.actuator[channel]) and follows its target (the command plus its trim input, the sum
// clamped to the limits) by a rate-limited first-order lag. Channels without dynamics are at
// their target at once.
#include "fdmkit/dynamics/actuators.hpp"

#include <algorithm>

namespace fdmkit {
namespace {

// The trim input of a surface (added to its command), or -1.
constexpr int trim_channel(int c) {
  if (c == int(Control::Elevator)) return int(Control::ElevatorTrim);
  if (c == int(Control::Aileron)) return int(Control::AileronTrim);
  if (c == int(Control::Rudder)) return int(Control::RudderTrim);
  return -1;
}

double clamped(const AircraftModel& model, int c, double v) {
  return std::clamp(v, model.limits.lo[c], model.limits.hi[c]);
}

}  // namespace

// Commands are checked where they enter (scenario load, trim bounds, control law, UDP) and pass
// as given: the trim solver's diagnosis relaxes the limits to find how far past them a trim
// would need a surface. The trim input, clamped to its own limits, cannot push the sum past the
// surface's limits (nor further out than the command already is).
double actuator_target(const AircraftModel& model, const Controls& commands, int c) {
  const double cmd = commands.u[c];
  const int tc = trim_channel(c);
  if (tc < 0) return cmd;
  const double sum = cmd + clamped(model, tc, commands.u[tc]);
  return std::clamp(sum, std::min(model.limits.lo[c], cmd), std::max(model.limits.hi[c], cmd));
}

double actuator_rate(const ActuatorSpec& a, double position, double target) {
  const double tau = a.time_constant > 0.0 ? a.time_constant : kRateLimitTimeConstant;
  const double rate = (target - position) / tau;
  return a.rate_limit > 0.0 ? std::clamp(rate, -a.rate_limit, a.rate_limit) : rate;
}

Controls surface_positions(const AircraftModel& model, const State& x, const Controls& commands) {
  Controls s;
  for (int c = 0; c < kControlCount; ++c) {
    const int o = model.layout.actuator[c];
    s.u[c] = o >= 0 ? x.x[static_cast<std::size_t>(o)] : actuator_target(model, commands, c);
  }
  return s;
}

Controls settled_surfaces(const AircraftModel& model, const Controls& commands) {
  Controls s;
  for (int c = 0; c < kControlCount; ++c) s.u[c] = actuator_target(model, commands, c);
  return s;
}

void settle_actuators(const AircraftModel& model, const Controls& commands, State& x) {
  // Only channels with dynamics have a state.
  for (int c = 0; c < kControlCount; ++c)
    if (const int o = model.layout.actuator[c]; o >= 0) x.x[static_cast<std::size_t>(o)] = actuator_target(model, commands, c);
}

void actuator_rates(const AircraftModel& model, const State& x, const Controls& commands,
                    StateDerivative& xdot) {
  for (int c = 0; c < kControlCount; ++c) {
    const int o = model.layout.actuator[c];
    if (o < 0) continue;
    const auto k = static_cast<std::size_t>(o);
    xdot.x[k] = actuator_rate(model.actuators[c], x.x[k], actuator_target(model, commands, c));
  }
}

}  // namespace fdmkit
