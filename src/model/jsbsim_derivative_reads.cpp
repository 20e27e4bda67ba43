// What one derivative evaluation of a JSBSim aircraft reads, compiled once at load: the built-ins
// and held properties its aerodynamics range and the forces after it read. The evaluation writes
// and copies only these (the rest of the property array cannot change its result).
#include <algorithm>

#include "fdmkit/model/jsbsim_model.hpp"

namespace fdmkit {

void jsbsim_compile_derivative_reads(JsbsimModel& jm) {
  std::vector<int> read = jm.program->slots_read(0, jm.aero_end);
  auto add = [&](int slot) { if (slot >= 0) read.push_back(slot); };
  for (int s : jm.force_slots) add(s);
  for (int s : jm.moment_slots) add(s);
  for (const JsbsimEngine& e : jm.propulsion.engines) add(e.thrust_lbs), add(e.torque_lbsft);
  // A propeller's P-factor and gyroscopic moment read its in-flow and speed (FGPropeller).
  auto add_propeller = [&](const JsbsimPropeller& pr) { add(pr.out.induced_velocity_fps), add(pr.out.propeller_rpm); };
  for (const auto& pe : jm.propulsion.pistons) add_propeller(pe.propeller);
  for (const auto& ee : jm.propulsion.electrics) add_propeller(ee.propeller);
  for (const auto& te : jm.propulsion.turboprops) add_propeller(te.propeller);
  for (const auto& tp : jm.propulsion.turbine_propellers) add_propeller(tp);
  for (const JsbsimModel::Strut& st : jm.struts) {  // <strut_force> functions run on the same array
    for (int slot : jm.program->slots_read(st.begin, st.end)) add(slot);
    add(st.slot);
  }
  for (const JsbExternalForce& e : jm.external_forces) {
    add(e.magnitude_slot);
    for (int s : e.direction_slots) add(s);
  }
  std::sort(read.begin(), read.end());
  read.erase(std::unique(read.begin(), read.end()), read.end());
  auto is_read = [&](int slot) { return std::binary_search(read.begin(), read.end(), slot); };
  jm.derivative_sources.clear();
  for (const JsbSourceBinding& b : jm.sources)
    if (is_read(b.slot)) jm.derivative_sources.push_back(b);
  jm.derivative_inputs.clear();
  for (int slot : read)
    if (std::none_of(jm.derivative_sources.begin(), jm.derivative_sources.end(),
                     [&](const JsbSourceBinding& b) { return b.slot == slot; }))
      jm.derivative_inputs.push_back(slot);
}

}  // namespace fdmkit
