#pragma once
// JSBSim <channel> components (JSBSim's src/models/flight_control/FG*.cpp) translated into
// fdmkit's FCS library (model/fcs.hpp) over the JSBSim property array: every input, output and
// "number or property" parameter is a slot of the tape, fcs_function and scheduled_gain bodies
// are compiled onto the tape and run by the FCS as tape ranges, in JSBSim's component order.
#include <functional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "fdmkit/model/fcs.hpp"
#include "jsbsim_tape.hpp"

namespace fdmkit {

struct JsbFcsChannel {
  const JsbFile* f = nullptr;
  pugi::xml_node node;  // the <channel>
};

// JSBSim's default output of a component: fcs/<name> (lower case, spaces as '-') when the name
// has no '/', else the name itself (FGFCSComponent).
std::string jsbsim_component_output(const std::string& name);

class JsbFcsBuilder {
 public:
  using Unsupported = std::function<void(const JsbFile&, const pugi::xml_node&, const std::string&)>;
  JsbFcsBuilder(JsbsimTape& tape, Unsupported unsupported) : tape_(tape), unsupported_(std::move(unsupported)) {}

  // Pass 1: every component's output properties exist before any function is compiled.
  void declare(const std::vector<JsbFcsChannel>& channels);
  // Pass 2: the components, in file order, functions appended to the tape. dt: the frame time.
  // Signals (defaults, names, constant flags) are filled by finish() once the tape is finished.
  void build(const std::vector<JsbFcsChannel>& channels, double dt);
  bool empty() const { return sys_.components.empty(); }
  // The system over the finished tape's slots, states assigned and prepared for dt.
  FcsSystem finish(const DaveProgram* program, const std::vector<double>& defaults, const std::vector<std::string>& names,
                   double dt);

 private:
  void component(const JsbFile& f, const pugi::xml_node& n, double channel_dt);
  int param(const JsbFile& f, const pugi::xml_node& n);  // a number or a property (maybe negated)
  int param_child(const JsbFile& f, const pugi::xml_node& n, const char* child, double fallback);
  FcsInput input(const JsbFile& f, const pugi::xml_node& n, const std::string& text);
  int condition(const JsbFile& f, const pugi::xml_node& n, FcsComponent& c);
  [[noreturn]] void fail(const JsbFile& f, const pugi::xml_node& n, const std::string& what) const;

  JsbsimTape& tape_;
  Unsupported unsupported_;
  FcsSystem sys_;
  std::vector<std::pair<int, int>> pending_negations_;  // (property, its negation) for this component
  std::vector<int> negated_;  // slot -> its negation's slot (a "-prop" parameter), built on demand
};

}  // namespace fdmkit
