// Memory layout of a flight-control system (model/fcs.hpp): which states each component keeps.
#include "fdmkit/model/fcs.hpp"

namespace fdmkit {

int fcs_state_count(const FcsComponent& c) {
  int n = 0;
  switch (c.kind) {
    case FcsKind::Lag:
    case FcsKind::LeadLag:
    case FcsKind::Washout:
    case FcsKind::SecondOrder: n = 5; break;  // initialised flag, two inputs, two outputs back
    case FcsKind::Pid:
    case FcsKind::Integrator: n = 3; break;   // integral, input one and two frames back
    case FcsKind::Actuator: n = 6; break;     // initialised, output, lag in/out, rate-limit and hysteresis outputs
    case FcsKind::Sensor:
    case FcsKind::Accelerometer:
    case FcsKind::Gyro:
    case FcsKind::Magnetometer: n = 3; break; // lag input and output back, accumulated drift
    case FcsKind::LinearActuator: n = 6; break;  // remembered input, spins, direction, offset, lag in/out
    default: break;
  }
  if (c.delay_frames > 0) n += c.delay_frames + 1;  // the ring and its index
  return n;
}

void fcs_assign_states(FcsSystem& fcs) {
  int n = 0;
  for (FcsComponent& c : fcs.components) {
    c.state_count = fcs_state_count(c);
    c.state = c.state_count > 0 ? n : -1;
    n += c.state_count;
  }
  for (FcsChannel& ch : fcs.channels) ch.counter_state = n++;
  fcs.state_count = n;
  fcs.state_defaults.assign(static_cast<std::size_t>(n), 0.0);
  for (const FcsComponent& c : fcs.components) {
    // A switch's delay line starts at its default when that is a number (JSBSim fills it so).
    if (c.kind == FcsKind::Switch && c.delay_frames > 0 && c.default_value.slot >= 0) {
      const auto slot = static_cast<std::size_t>(c.default_value.slot);
      if (slot < fcs.signal_constant.size() && fcs.signal_constant[slot]) {
        const double v = (c.default_value.negate ? -1.0 : 1.0) * fcs.signal_defaults[slot];
        const int ring = c.state + c.state_count - (c.delay_frames + 1);
        for (int k = 0; k < c.delay_frames - 1; ++k) fcs.state_defaults[static_cast<std::size_t>(ring + k)] = v;
      }
    }
  }
  // A channel's counter starts at its rate, so that its first frame counts from zero (JSBSim).
  for (const FcsChannel& ch : fcs.channels)
    fcs.state_defaults[static_cast<std::size_t>(ch.counter_state)] = ch.exec_rate < 1 ? 1 : ch.exec_rate;
}

}  // namespace fdmkit
