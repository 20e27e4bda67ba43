#pragma once
// A JSBSim aircraft's <propulsion>: its engines (each with one thruster) and tanks, compiled onto
// the aircraft's property array. Parameters are kept in JSBSim's units (lbs, lbs/hr, percent of
// N1/N2, psf) because the engine laws are written in them; the engine state (N1, N2, phase, fuel
// flow, tank contents ...) lives in property slots, held between frames like the FCS's
// (dynamics/jsbsim_propulsion.hpp steps it once per frame). Built by src/io/jsbsim_propulsion.cpp.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdmkit/math/rotation.hpp"
#include "fdmkit/model/jsbsim_piston.hpp"

namespace fdmkit {

// A <turbine_engine> (JSBSim's FGTurbine): parameters and the slots it reads and writes.
struct JsbsimTurbine {
  double milthrust_lbs = 10000.0, maxthrust_lbs = 10000.0;
  double bypass_ratio = 0.0;
  double tsfc = 0.8, atsfc = 1.7;            // lbs/hr per lbf (used when the slot below is -1)
  int tsfc_slot = -1, atsfc_slot = -1;       // a <tsfc>/<atsfc> given as a function
  double idle_n1 = 30.0, idle_n2 = 60.0;     // percent
  double ignition_n1 = 5.21, ignition_n2 = 25.18;
  double n1_spinup = 1.0, n2_spinup = 3.0, n1_start_rate = 1.4, n2_start_rate = 2.0;
  double n1_spindown = 2.0, n2_spindown = 2.0;
  int augmented = 0, augmethod = 0;
  bool disable_windmill = false;
  double idle_ff_pph = 0.0;                  // JSBSim's estimate milthrust^0.2 * 107
  // Spool-rate delays (FGSpoolUp: factor * 90 / (bypass + 3)), percent per second at full N2.
  double n1_up_delay = 0.0, n1_down_delay = 0.0, n2_up_delay = 0.0, n2_down_delay = 0.0;
  int n1_up_slot = -1, n1_down_slot = -1, n2_up_slot = -1, n2_down_slot = -1;  // function overrides
  // The thrust tables (<function name="IdleThrust"> ...), computed on the tape; -1 if absent.
  int idle_thrust_slot = -1, mil_thrust_slot = -1, aug_thrust_slot = -1;

  // State and outputs (propulsion/engine[i]/...): the names FGTurbine and FGEngine bind, plus
  // fdmkit's own for the state JSBSim keeps in members (.../fdmkit/...).
  int n1 = -1, n2 = -1, phase = -1, starter = -1, cutoff = -1, augmentation = -1;
  int fuel_flow_pph = -1, egt_degc = -1, oil_temp_degk = -1, oil_pressure_psi = -1, nozzle_pos = -1,
      epr = -1, n2norm = -1, tsfc_corrected = -1, stalled = -1, seized = -1;
  int max_n1 = -1, max_n2 = -1, bleed = -1;  // settable (MaxN1, MaxN2, bleed-factor)
};

// The phases of FGTurbine, as held in JsbsimTurbine::phase.
enum class JsbTurbinePhase : int { Off = 0, Run = 1, SpinUp = 2, Start = 3, Stall = 4, Seize = 5, Trim = 6 };

// A <rocket_engine> (JSBSim's FGRocket). Liquid (no thrust table): the propellant flow is
// propflowmax (slfuelflowmax + sloxiflowmax) times the throttle, split fuel:oxidiser 1:MxR, and the
// vacuum thrust Isp times the previous frame's flow. Solid (a thrust_table of the propellant burnt):
// lit by a throttle of exactly 1, it burns to the end whatever the throttle; the flow is thrust / Isp.
struct JsbsimRocket {
  double buildup_s = 0.0, min_throttle = 0.0, max_throttle = 1.0;
  double prop_flow_max_pps = 0.0;  // fuel plus oxidiser at full throttle, lbs/s
  JsbsimCurve thrust_table;        // propellant burnt, lbs -> vacuum thrust, lbs; empty: liquid
  int isp_function = -1;           // an <isp> given as a function: its slot, copied into isp each frame
  // Settable parameters (propulsion/engine[i]/isp, mixture-ratio, thrust-variation_pct,
  // total-isp-variation_pct: the variations are fractions, as FGRocket keeps them).
  int isp = -1, mixture_ratio = -1, thrust_variation = -1, isp_variation = -1;
  // Outputs and the members FGRocket keeps between frames.
  int vac_thrust = -1, total_impulse = -1, vac_impulse = -1, oxi_flow_pps = -1;
  int burn_time = -1, propellant_burnt = -1, fuel_expended = -1, oxidizer_expended = -1, pct_power = -1, flameout = -1;
  bool solid() const { return !thrust_table.empty(); }
};

enum class JsbEngineKind : std::uint8_t { Turbine, Piston, Electric, Rocket, Turboprop };
enum class JsbThrusterKind : std::uint8_t { Direct, Nozzle, Propeller };

// One <engine>: its kind (an index into the per-kind vector), thruster, feeds and common slots.
struct JsbsimEngine {
  JsbEngineKind kind = JsbEngineKind::Turbine;
  int index = 0;                          // into JsbsimPropulsion::turbines (per kind)
  std::string file;                       // the engine file, for messages
  JsbThrusterKind thruster = JsbThrusterKind::Direct;
  double nozzle_area_ft2 = 0.0;
  // A turbine driving a <propeller>: its index in JsbsimPropulsion::turbine_propellers (JSBSim's
  // FGTurbine hands its thrust, lbs, to FGPropeller::Calculate as the power in ft lbs/s); -1: none.
  int turbine_propeller = -1;
  Vec3 location_B = Vec3::Zero();         // the thruster's, from the body reference origin, m
  Mat3 R_BT = Mat3::Identity();           // thruster axes to body axes (JSBSim's FGForce mT)
  std::vector<int> feeds;                 // tank indices
  // Slots: inputs (FGFCS positions), FGEngine's outputs, and the state JSBSim keeps.
  int throttle_pos = -1, mixture_pos = -1;
  int running = -1;                       // propulsion/engine[i]/set-running (FGEngine::Running)
  int thrust_lbs = -1;                    // the thruster's thrust, held over the step
  // The thruster's moment on the aircraft about its own x axis (a propeller's torque reaction,
  // JsbsimThrusterOutput::torque_lbsft), lbs ft, held over the step; 0 for turbines.
  int torque_lbsft = -1;
  int fuel_flow_pps = -1, fuel_flow_gph = -1, fuel_used_lbs = -1, starved = -1, reverser_rad = -1;
};

// A <tank> (JSBSim's FGTank).
struct JsbsimTank {
  bool oxidizer = false;
  Vec3 location_B = Vec3::Zero(), drain_location_B = Vec3::Zero();  // m, body axes from the origin
  double capacity_lbs = 0.0, unusable_lbs = 0.0, density_lbs_per_gal = 6.6;
  double radius_m = 0.0, inertia_factor = 1.0;  // a liquid's "shrinking snowball" inertia
  int contents = -1, priority = -1, pct_full = -1;  // propulsion/tank[i]/...
  int unusable_gal = -1;  // propulsion/tank[i]/unusable-volume-gal: a script may set it (FGTank ties it)
  double unusable(const double* v) const { return unusable_gal >= 0 ? v[unusable_gal] * density_lbs_per_gal : unusable_lbs; }
};

struct JsbsimPropulsion {
  std::vector<JsbsimEngine> engines;
  std::vector<JsbsimTurbine> turbines;
  std::vector<JsbsimPistonPropeller> pistons;     // JsbEngineKind::Piston (its propeller with it)
  std::vector<JsbsimElectricPropeller> electrics;  // JsbEngineKind::Electric
  std::vector<JsbsimRocket> rockets;               // JsbEngineKind::Rocket
  std::vector<JsbsimPropeller> turbine_propellers;  // JsbsimEngine::turbine_propeller
  std::vector<JsbsimTurbopropPropeller> turboprops;  // JsbEngineKind::Turboprop
  std::vector<JsbsimTank> tanks;
  double fuel_density_lbs_per_gal = 6.02;  // FGEngine's, or the last fuel tank's
  // The engines' <function>s (thrust tables ...): tape instructions [fn_begin, fn_end), run each
  // frame before the engines.
  int fn_begin = 0, fn_end = 0;
  // Global commands (FGPropulsion's setters copy them into every engine when written; fdmkit sees
  // a write as a change from the value last applied, held in the *_applied slot).
  int starter_cmd = -1, cutoff_cmd = -1, set_running = -1;
  int starter_applied = -1, cutoff_applied = -1, set_running_applied = -1;
  int total_fuel_lbs = -1, total_oxidizer_lbs = -1;
  // FGFCS's default engine positions: each frame, before the channels, position = command
  // (throttle, mixture, advance, feather of every <engine>); {command slot, position slot}.
  std::vector<std::array<int, 2>> fcs_copies;
  // The slots a frame advances, and two copies of each: from before the frame and after it (a
  // frame run again restores a slot from before unless the script changed it since).
  std::vector<int> state_slots, before_slots, after_slots;
  double dt_s = 1.0 / 120.0;  // the frame the engines were prepared for (JsbsimLoadOptions::dt_s)

  bool empty() const { return engines.empty() && tanks.empty(); }
};

}  // namespace fdmkit
