#pragma once
// One frame of a JSBSim aircraft's engines and tanks (FGPropulsion::Run): each engine reads its
// commands, advances its state held in property slots and writes its properties and thrust, then
// draws its fuel from its feed tanks (FGPropulsion::ConsumeFuel, FGTank::Drain). Explicit and dt-
// based as in JSBSim; the thrust it writes is held over the step (jsbsim_wrench applies it).
// No allocation, no name look-up.
#include "fdmkit/model/jsbsim_model.hpp"

namespace fdmkit {

// The air an engine works in, in JSBSim's units.
struct JsbEngineAir {
  double qbar_psf = 0.0;
  double temperature_R = 518.67;
  double tat_c = 15.0;          // total air temperature
  double density_ratio = 1.0;   // over the standard sea-level density
  double pressure_psf = 2116.22;
  // The propeller's inflow: the aircraft's velocity relative to the air and its angular velocity
  // (body axes, m/s and rad/s) and the CG (from the body reference origin, m).
  Vec3 v_air_B = Vec3::Zero(), w_air_B = Vec3::Zero(), cg_B = Vec3::Zero();
};

// What one engine's frame gave (the same shape as h7's JsbsimThrusterOutput).
struct JsbsimTurbineOutput {
  double thrust_lbs = 0.0;
  double torque_lbsft = 0.0;
  double fuel_flow_pps = 0.0;
};

// One frame of a turbine (FGTurbine::Calculate): throttle from props (above 1: the afterburner's
// share, augmethod 2), state in props. running/starved: FGEngine's flags (in props too).
// trimming: settle to the steady state of the current commands.
JsbsimTurbineOutput jsbsim_turbine_step(const JsbsimTurbine& t, const JsbsimEngine& e, double* props,
                                        const JsbEngineAir& air, double dt_s, bool trimming);

// FGFCS's default engine positions (position = command), before the flight-control channels.
void jsbsim_engine_positions(const JsbsimPropulsion& p, double* props);

// The frame: global commands, every engine, the fuel they burn over dt, the tanks' properties.
// redo_frame: the frame at the same time again (a script changed a property after it ran): the
// state slots start from before the frame unless the script wrote them.
void jsbsim_propulsion_frame(const JsbsimPropulsion& p, double* props, const JsbEngineAir& air,
                             bool redo_frame, bool trimming);

}  // namespace fdmkit
