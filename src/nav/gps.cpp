#include "fdmkit/nav/gps.hpp"

namespace fdmkit {

const GpsFix& Gps::update(const EarthModel& earth, const State& x, const Evaluation& ev, double t) {
  const double period = 1.0 / spec_.rate_hz;
  const double eps = 1e-9 * period;
  if (t + eps < static_cast<double>(next_fix_) * period) return fix_;
  while (static_cast<double>(next_fix_) * period <= t + eps) ++next_fix_;
  // Position noise in the local NED axes, applied in I and converted back, so the same model
  // serves a flat, round or ellipsoidal Earth.
  const Vec3 dr_N(spec_.horizontal_noise * stream_.next(), spec_.horizontal_noise * stream_.next(),
                  spec_.vertical_noise * stream_.next());
  const Vec3 dv_N(spec_.velocity_noise * stream_.next(), spec_.velocity_noise * stream_.next(),
                  spec_.velocity_noise * stream_.next());
  fix_.time_s = t;
  fix_.position = earth.geodetic(Vec3(x.r_I()) + ev.R_IN * dr_N, t);
  fix_.v_EB_N = ev.v_EB_N + dv_N;
  return fix_;
}

}  // namespace fdmkit
