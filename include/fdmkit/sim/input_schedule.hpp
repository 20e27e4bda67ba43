#pragma once
// Control inputs over time: per channel a sum of signals (constant, step, doublet, ramp,
// piecewise-linear). Evaluated without allocation.
#include <array>
#include <vector>

#include "fdmkit/dynamics/controls.hpp"

namespace fdmkit {

enum class SignalKind { Constant, Step, Doublet, Ramp, PiecewiseLinear };

struct Signal {
  SignalKind kind = SignalKind::Constant;
  double value = 0.0;      // constant value, step/doublet amplitude, ramp end value
  double start = 0.0;      // s: step time, doublet start, ramp start
  double duration = 0.0;   // s: doublet half-period width, ramp duration
  std::vector<double> times;   // piecewise-linear breakpoints (strictly increasing), s
  std::vector<double> values;  // piecewise-linear values (clamped outside)

  double at(double t) const;
};

class InputSchedule {
 public:
  void add(Control c, Signal s) {
    auto& ch = channels_[static_cast<int>(c)];
    if (ch.empty()) active_[static_cast<std::size_t>(active_count_++)] = static_cast<int>(c);
    ch.push_back(std::move(s));
  }
  bool has(Control c) const { return !channels_[static_cast<int>(c)].empty(); }
  bool empty() const { return active_count_ == 0; }
  // Controls at time t: the base values plus every signal of each channel.
  Controls at(double t, const Controls& base) const;

 private:
  std::array<std::vector<Signal>, kControlCount> channels_{};
  // The channels with signals, so that channels without any cost nothing in at().
  std::array<int, kControlCount> active_{};
  int active_count_ = 0;
};

}  // namespace fdmkit
