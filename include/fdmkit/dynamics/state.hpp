#pragma once
// The state of one aircraft, laid out by its compiled model (fdmkit/model/state_layout.hpp):
//   x  the continuous states, integrated: the rigid body first,
//        [0,3)   r_I      position of the centre of mass in the inertial frame I, m
//        [3,6)   v_IB_I   velocity of the centre of mass relative to I, in I axes, m/s
//        [6,10)  q_IB     attitude of B in I, unit quaternion (w, x, y, z)
//        [10,13) w_IB_B   angular velocity of B relative to I, in B axes, rad/s
//      then only the sub-states the model has (actuators, engines, fuel, stall memory).
//   d  the discrete values, held over a step and changed only between steps (turbulence samples,
//      failure latches, sampled control-law outputs). Integrators never touch them.
// Both are sized once, at the start of a run or an analysis (State(model.layout)); copying one
// state into another of the same model reuses the storage, so the step allocates nothing.
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "fdmkit/model/state_layout.hpp"

namespace fdmkit {

struct State {
  static constexpr int kRigid = StateLayout::kRigid;

  std::vector<double> x;
  std::vector<double> d;

  // The rigid body alone (no sub-states, no discrete values): what initial_state() builds.
  State() : x(kRigid, 0.0) {}
  explicit State(const StateLayout& layout)
      : x(static_cast<std::size_t>(layout.continuous), 0.0), d(static_cast<std::size_t>(layout.discrete), 0.0) {}

  int size() const { return static_cast<int>(x.size()); }
  // Grows (or shrinks) to the layout, keeping the rigid body and zeroing what is new.
  void conform(const StateLayout& layout) {
    x.resize(static_cast<std::size_t>(layout.continuous), 0.0);
    d.resize(static_cast<std::size_t>(layout.discrete), 0.0);
  }
  bool conforms(const StateLayout& layout) const {
    return size() == layout.continuous && static_cast<int>(d.size()) == layout.discrete;
  }

  Eigen::Map<Eigen::Vector3d> r_I() { return Eigen::Map<Eigen::Vector3d>(x.data()); }
  Eigen::Map<const Eigen::Vector3d> r_I() const { return Eigen::Map<const Eigen::Vector3d>(x.data()); }
  Eigen::Map<Eigen::Vector3d> v_IB_I() { return Eigen::Map<Eigen::Vector3d>(x.data() + 3); }
  Eigen::Map<const Eigen::Vector3d> v_IB_I() const {
    return Eigen::Map<const Eigen::Vector3d>(x.data() + 3);
  }
  Eigen::Quaterniond q_IB() const { return {x[6], x[7], x[8], x[9]}; }
  void set_q_IB(const Eigen::Quaterniond& q) {
    x[6] = q.w(); x[7] = q.x(); x[8] = q.y(); x[9] = q.z();
  }
  Eigen::Map<Eigen::Vector3d> w_IB_B() { return Eigen::Map<Eigen::Vector3d>(x.data() + 10); }
  Eigen::Map<const Eigen::Vector3d> w_IB_B() const {
    return Eigen::Map<const Eigen::Vector3d>(x.data() + 10);
  }

  // Projects the attitude back onto the unit sphere after an integration step.
  void normalize_attitude() {
    const double n2 = x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9];
    if (n2 > 0.0) {
      const double inv = 1.0 / std::sqrt(n2);
      for (int i = 6; i < 10; ++i) x[i] *= inv;
    } else {
      x[6] = 1.0; x[7] = x[8] = x[9] = 0.0;
    }
  }
  bool all_finite() const {
    for (double v : x)
      if (!std::isfinite(v)) return false;
    for (double v : d)
      if (!std::isfinite(v)) return false;
    return true;
  }
};

// The time derivative of the continuous states (x only; d stays empty).
using StateDerivative = State;

}  // namespace fdmkit
