#include "fdmkit/dynamics/fcs_commands.hpp"

#include <algorithm>

namespace fdmkit {

void fcs_commands(const AircraftModel& model, const State& x, Controls& u) {
  if (!model.fcs) return;
  const double* s = x.d.data() + model.layout.fcs_signals;
  for (const FcsControlBinding& b : model.fcs->commands) {
    const auto c = static_cast<std::size_t>(b.control);
    u.u[c] = std::clamp(b.scale * s[b.slot], model.limits.lo[c], model.limits.hi[c]);
  }
}

}  // namespace fdmkit
