#pragma once
// <propulsion> of a JSBSim aircraft (FGPropulsion, FGEngine, FGTurbine, FGThruster, FGNozzle,
// FGTank): engine and thruster files found by JSBSim's lookup rules, the engines' parameters and
// property slots, the tanks. read() declares every property (at the <propulsion> element, so the
// channels that follow may read them); compile() puts the engines' functions on the tape (after
// the flight-control system, as the range JsbsimPropulsion::fn_begin..fn_end).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "fdmkit/model/jsbsim_propulsion.hpp"
#include "jsbsim_tape.hpp"
#include "jsbsim_xml.hpp"

namespace fdmkit {

class JsbPropulsionReader {
 public:
  using Report = std::function<void(const JsbFile&, const pugi::xml_node&, const std::string&)>;
  // aircraft_dir: the aircraft file's directory (its Engines/ is searched first), root: the JSBSim
  // root (its engine/ next). unsupported: an error or, when allowed, a notice; notice: a notice.
  JsbPropulsionReader(JsbsimTape& tape, std::string aircraft_dir, std::string root, Report unsupported, Report notice)
      : tape_(tape), aircraft_dir_(std::move(aircraft_dir)), root_(std::move(root)),
        unsupported_(std::move(unsupported)), notice_(std::move(notice)) {}

  void read(const JsbFile& f, const pugi::xml_node& propulsion, double dt_s);
  void compile();
  JsbsimPropulsion take() { return std::move(out_); }

 private:
  std::string engine_path(const JsbFile& f, const pugi::xml_node& n, const std::string& file, const char* what) const;
  void tank(const JsbFile& f, const pugi::xml_node& t, int index);
  void engine(const JsbFile& f, const pugi::xml_node& e, int index);
  JsbsimTurbine turbine(const JsbFile& f, const pugi::xml_node& root, int index);
  JsbsimRocket rocket(const JsbFile& f, const pugi::xml_node& root, int index);
  // The engine file's <function>s (FGModelFunctions' pre-functions): each named property written
  // on the tape; `own` names get the propulsion/engine[i]/ prefix (FGTurbine's, FGTurboProp's).
  // Returns the slot of each own name found, -1 for one absent.
  std::vector<int> engine_functions(const JsbFile& f, const pugi::xml_node& root, int index,
                                    std::initializer_list<const char*> own);
  void thruster(const JsbFile& f, const pugi::xml_node& th, JsbsimEngine& e, int index);
  int state(const std::string& name, double value);  // a slot the frame advances
  void register_slots(std::initializer_list<int> slots);
  void register_state(const JsbsimPropeller& p);
  void register_state(const JsbsimPistonPropeller& u);

  JsbsimTape& tape_;
  std::string aircraft_dir_, root_;
  Report unsupported_, notice_;
  JsbsimPropulsion out_;
  std::vector<std::unique_ptr<JsbDocument>> docs_;  // engine and thruster files: nodes point into them
  struct Pending { const JsbFile* f; pugi::xml_node fn; int dst; bool table = false; };  // table: a bare <table>
  std::vector<Pending> functions_;
};

}  // namespace fdmkit
