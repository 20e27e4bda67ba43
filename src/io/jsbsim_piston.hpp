#pragma once
// Reading a JSBSim <piston_engine> (or <electric_engine>) file and its <propeller> thruster file into a
// JsbsimPistonPropeller (FGPiston's and FGPropeller's constructors define every element), and
// declaring the properties FGEngine, FGPiston and FGPropeller bind for the engine's number.
#include <string>

#include <pugixml.hpp>

#include "fdmkit/model/jsbsim_piston.hpp"
#include "jsbsim_tape.hpp"

namespace fdmkit {

// engine_root: <piston_engine> of the engine file, thruster_root: <propeller> of the thruster file;
// declares/reads the unit's properties for engine number `index` on the tape. The files are named
// by path (read again for the lines of errors when the documents came from load_jsbsim_xml).
// aircraft_thruster: the aircraft's <thruster> element, where JSBSim reads <sense> and
// <p_factor> (FGPropeller looks in the thruster element's parent); absent: the propeller file's.
JsbsimPistonPropeller read_jsbsim_piston(const pugi::xml_node& engine_root, const std::string& engine_file,
                                         const pugi::xml_node& thruster_root, const std::string& thruster_file,
                                         int index, JsbsimTape& tape,
                                         const pugi::xml_node& aircraft_thruster = pugi::xml_node(),
                                         const JsbFile* aircraft_file = nullptr);
// The same with the files' lines already at hand.
JsbsimPistonPropeller read_jsbsim_piston(const pugi::xml_node& engine_root, const JsbFile& engine_file,
                                         const pugi::xml_node& thruster_root, const JsbFile& thruster_file,
                                         int index, JsbsimTape& tape,
                                         const pugi::xml_node& aircraft_thruster = pugi::xml_node(),
                                         const JsbFile* aircraft_file = nullptr);

// <turboprop_engine> (FGTurboProp) driving a <propeller>. power_vc_slot: the slot the engine's
// EnginePowerVC function writes (JsbPropulsionReader compiles the engine's functions).
JsbsimTurbopropPropeller read_jsbsim_turboprop(const pugi::xml_node& engine_root, const JsbFile& engine_file,
                                               const pugi::xml_node& thruster_root, const JsbFile& thruster_file,
                                               int index, JsbsimTape& tape, int power_vc_slot,
                                               const pugi::xml_node& aircraft_thruster = pugi::xml_node(),
                                               const JsbFile* aircraft_file = nullptr);

// A <propeller> driven by a turbine (FGTurbine hands it its thrust as the power): the propeller's
// parameters and properties for engine number `index`.
JsbsimPropeller read_jsbsim_propeller(const pugi::xml_node& thruster_root, const JsbFile& thruster_file, int index,
                                      JsbsimTape& tape, const pugi::xml_node& aircraft_thruster = pugi::xml_node(),
                                      const JsbFile* aircraft_file = nullptr);

// An internal table (FGTable without lookup properties): 1-D "key value" rows or 2-D with a line of
// column keys; commas separate numbers as spaces do.
JsbsimCurve read_jsbsim_curve(const JsbFile& f, const pugi::xml_node& table);

// Loads both files (for tests and tools): the root elements must be <piston_engine> and <propeller>.
JsbsimPistonPropeller load_jsbsim_piston(const std::string& engine_path, const std::string& thruster_path,
                                         int index, JsbsimTape& tape);

// <electric_engine> (FGElectric: <power>, watts by default) driving a <propeller>, the same way.
JsbsimElectricPropeller read_jsbsim_electric(const pugi::xml_node& engine_root, const JsbFile& engine_file,
                                             const pugi::xml_node& thruster_root, const JsbFile& thruster_file,
                                             int index, JsbsimTape& tape,
                                             const pugi::xml_node& aircraft_thruster = pugi::xml_node(),
                                             const JsbFile* aircraft_file = nullptr);
JsbsimElectricPropeller load_jsbsim_electric(const std::string& engine_path, const std::string& thruster_path,
                                             int index, JsbsimTape& tape);

}  // namespace fdmkit
