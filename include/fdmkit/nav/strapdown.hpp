#pragma once
// Pure inertial navigation: attitude from the gyros (quaternion), velocity and position from the
// specific force plus gravity, in the local-level frame N of a fixed point on the Earth (a flat
// NED frame: its curvature and the transport rate are neglected). On a rotating Earth the Earth
// rate is removed from the gyros and the Coriolis term is kept; gravity is the effective gravity
// (gravitation plus centripetal) of that point. On fdmkit's flat, non-rotating Earth the
// mechanisation is exact.
#include <vector>

#include "fdmkit/nav/imu.hpp"

namespace fdmkit {

struct InertialState {
  Vec3 p_N = Vec3::Zero();   // position relative to the frame's origin, m
  Vec3 v_N = Vec3::Zero();   // velocity relative to the Earth, m/s
  Quat q_NB = Quat::Identity();
};

struct StrapdownFrame {
  Vec3 g_N = Vec3(0.0, 0.0, 9.80665);   // effective gravity, m/s^2
  Vec3 w_IE_N = Vec3::Zero();           // Earth rate in the frame, rad/s (0 on a flat Earth)
};

// Integrates from x0 at times[0] through the samples (imu[k] taken at times[k]); returns the state
// at every sample time (result[0] = x0). Each interval is one RK4 step with the samples
// interpolated linearly between its ends.
std::vector<InertialState> strapdown(const InertialState& x0, const std::vector<double>& times,
                                     const std::vector<ImuSample>& imu, const StrapdownFrame& frame);

}  // namespace fdmkit
