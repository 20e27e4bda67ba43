#include "fdmkit/sim/input_schedule.hpp"

#include <algorithm>

namespace fdmkit {

double Signal::at(double t) const {
  switch (kind) {
    case SignalKind::Constant:
      return value;
    case SignalKind::Step:
      return t >= start ? value : 0.0;
    case SignalKind::Doublet:
      // +value for `duration`, then -value for `duration`, then 0.
      if (t < start) return 0.0;
      if (t < start + duration) return value;
      if (t < start + 2.0 * duration) return -value;
      return 0.0;
    case SignalKind::Ramp:
      if (t <= start) return 0.0;
      if (duration <= 0.0 || t >= start + duration) return value;
      return value * (t - start) / duration;
    case SignalKind::PiecewiseLinear: {
      if (times.empty()) return 0.0;
      if (t <= times.front()) return values.front();
      if (t >= times.back()) return values.back();
      const auto it = std::upper_bound(times.begin(), times.end(), t);
      const std::size_t i = static_cast<std::size_t>(it - times.begin()) - 1;
      const double f = (t - times[i]) / (times[i + 1] - times[i]);
      return values[i] + f * (values[i + 1] - values[i]);
    }
  }
  return 0.0;
}

Controls InputSchedule::at(double t, const Controls& base) const {
  Controls u = base;
  for (int k = 0; k < active_count_; ++k) {
    const int c = active_[static_cast<std::size_t>(k)];
    for (const Signal& s : channels_[c]) u.u[c] += s.at(t);
  }
  return u;
}

}  // namespace fdmkit
