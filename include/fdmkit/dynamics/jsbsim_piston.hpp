#pragma once
// One frame of a JSBSim piston engine (or electric motor) and its propeller (FGPiston::Calculate, then
// FGPropeller::Calculate with the engine's power), explicit and dt-based as JSBSim runs its
// engines once per frame. No allocation, no string look-up.
#include "fdmkit/model/jsbsim_piston.hpp"

namespace fdmkit {

struct JsbsimThrusterOutput {
  double thrust_lbs = 0;    // along the thruster axis
  double torque_lbsft = 0;  // about the thruster axis: -sense * engine power / omega (FGPropeller's vTorque)
  double fuel_flow_pps = 0;
};

// One frame: reads commands/atmosphere from props, advances the engine and propeller state held in
// props, writes its properties (engine-rpm, propeller-rpm, power-hp, thrust-lbs,
// fuel-flow-rate-pps/gph, ...). The thrust is that of the RPM at the frame's start; the RPM then
// moves by the torque difference over dt (FGPropeller). inflow_fps: the air's speed into the
// propeller disc along the thruster axis; fuel_available: the tanks that feed it are not empty.
// trimming: settle to steady state for the current commands (FGPropulsion::GetSteadyState:
// frames of 0.5 s until the thrust changes by less than 1e-4 lbs for 120 frames, 6000 at most).
JsbsimThrusterOutput jsbsim_piston_propeller_step(const JsbsimPistonPropeller& unit, double* props,
                                                  double inflow_fps, bool fuel_available, double dt_s,
                                                  bool trimming);

// The same for an electric motor (FGElectric::Calculate): its power is <power> times the throttle.
JsbsimThrusterOutput jsbsim_electric_propeller_step(const JsbsimElectricPropeller& unit, double* props,
                                                    double inflow_fps, double dt_s, bool trimming);

// FGPropeller::Calculate alone, with the power (hp) its engine gives (a turbine's thrust over 550).
JsbsimThrusterOutput jsbsim_propeller_frame(const JsbsimPropeller& propeller, double* props, double hp,
                                            double inflow_fps, double dt_s);

// The same for a turboprop (FGTurboProp::Calculate, then FGPropeller with its power). qbar_psf and
// tat_c: the dynamic pressure and total air temperature (the engine's FGEngine inputs); starved:
// FGEngine's flag, from the last frame's fuel draw.
JsbsimThrusterOutput jsbsim_turboprop_propeller_step(const JsbsimTurbopropPropeller& unit, double* props,
                                                     double inflow_fps, double qbar_psf, double tat_c, bool starved,
                                                     double dt_s, bool trimming);

}  // namespace fdmkit
