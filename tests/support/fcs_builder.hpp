#pragma once
// Builds small flight-control systems (model/fcs.hpp) by hand for the FCS tests.
#include <string>
#include <vector>

#include "fdmkit/dynamics/fcs_run.hpp"
#include "fdmkit/model/fcs.hpp"

namespace fdmkit::test {

struct FcsBuilder {
  FcsSystem f;
  std::vector<double> s, st;
  std::uint64_t step = 0;
  double dt = 0.01;

  int signal(const std::string& name, double value = 0.0) {
    f.signal_names.push_back(name);
    f.signal_defaults.push_back(value);
    f.signal_constant.push_back(false);
    return static_cast<int>(f.signal_defaults.size()) - 1;
  }
  int number(double value) {
    const int k = signal("#" + std::to_string(value), value);
    f.signal_constant[static_cast<std::size_t>(k)] = true;
    return k;
  }
  // Adds a component whose output is a new signal named `name`; returns its index.
  int add(FcsKind kind, const std::string& name, std::vector<FcsInput> inputs = {}) {
    FcsComponent c;
    c.kind = kind;
    c.name = name;
    c.inputs = std::move(inputs);
    if (kind != FcsKind::Distributor) c.output = signal(name);
    if (kind == FcsKind::Integrator) c.integration = FcsIntegration::Trap;
    f.components.push_back(std::move(c));
    return static_cast<int>(f.components.size()) - 1;
  }
  FcsComponent& at(int k) { return f.components[static_cast<std::size_t>(k)]; }
  void done(double step_dt) {
    dt = step_dt;
    fcs_assign_states(f);
    fcs_prepare(f, dt);
    s = f.signal_defaults;
    st = f.state_defaults;
    step = 0;
  }
  void run() { fcs_run(f, s.data(), st.data(), dt, step++); }
  double& operator[](int slot) { return s[static_cast<std::size_t>(slot)]; }
  double out(int component) { return s[static_cast<std::size_t>(at(component).output)]; }
};

}  // namespace fdmkit::test
