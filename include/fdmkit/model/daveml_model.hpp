#pragma once
// DAVE-ML blocks of an aircraft model: a compiled program plus the bindings of its inputs to
// fdmkit quantities and of its outputs to coefficients, forces, moments or control positions.
// Resolved once at load time (io/daveml_aircraft.cpp); the step evaluates each block on a
// stack array of DaveProgram::kMaxSlots values, with no strings and no allocation.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fdmkit/env/geodesy.hpp"
#include "fdmkit/model/dave_program.hpp"

namespace fdmkit {

// What fdmkit feeds into a DAVE-ML input (SI inside; the binding's scale converts to the file's
// units and carries the sign convention).
enum class DaveSource : std::uint8_t {
  TrueAirspeed,        // m/s
  EquivalentAirspeed,  // m/s, tas * sqrt(rho / rho_sl)
  Alpha,               // rad
  Beta,                // rad
  RollRate,            // rad/s, body rates relative to the air mass
  PitchRate,
  YawRate,
  AltMsl,              // m
  Mach,
  Qbar,                // Pa
  Phi,                 // rad, Euler angles of B in the local NED frame
  Theta,
  Psi,
  Latitude,            // rad, geodetic
  Longitude,           // rad
  Time,                // s
  Control,             // a Controls channel (index in `control`), after any control law
  Schedule,            // a function of time given by the scenario (index in `schedule`), file units
  CrossTrack,          // m, lateral deviation from the scenario's desired track (DaveBlock::cross_track)
};

enum class DaveTarget : std::uint8_t {
  CX, CY, CZ,          // body-axis force coefficients (x fwd, y right, z down)
  Cl, Cm, Cn,          // body-axis moment coefficients about the moment reference point
  ForceX, ForceY, ForceZ,     // N, body axes, at the moment reference point
  MomentX, MomentY, MomentZ,  // N m, body axes, about the moment reference point
  Control,             // writes a Controls channel (control laws)
};

struct DaveInputBinding {
  int slot = -1;
  DaveSource source = DaveSource::TrueAirspeed;
  int control = 0;      // Controls index for DaveSource::Control, schedule index for Schedule
  double scale = 1.0;   // file value = scale * SI value
};

// A value over time (a scenario's command): held steps or linear between the points, constant
// outside them.
struct DaveSchedule {
  std::vector<double> times;   // s, strictly increasing
  std::vector<double> values;  // in the DAVE-ML variable's own units
  bool step = true;            // hold each value until the next time (else interpolate)
  double at(double t) const;
};

// A scenario's lateral deviation input (NESC check case 13.4): the distance of the aircraft right
// of a reference rhumb line minus the offset of the desired track, fed from a start time on
// (before it the input keeps its value). The start is a held 0/1 schedule, so the input switches
// between steps as scheduled commands do.
struct DaveCrossTrack {
  Ellipsoid ellipsoid = kWgs84;    // the scenario's Earth
  Geodetic origin{0.0, 0.0, 0.0};  // a point of the reference line (rad)
  double course = 0.0;             // rad, true course of the line, clockwise from north
  double offset = 0.0;             // m, the desired track lies this far right of the line
  int engage_schedule = -1;        // index in DaveBlock::schedules: 0 before the start, 1 after
};

struct DaveOutputBinding {
  int slot = -1;
  DaveTarget target = DaveTarget::CX;
  int control = 0;      // Controls index for DaveTarget::Control
  double scale = 1.0;   // SI value = scale * file value
};

struct DaveBlock {
  DaveProgramPtr program;
  std::vector<double> defaults;  // the program's defaults with the aircraft file's `set` values
  std::vector<DaveInputBinding> inputs;
  std::vector<DaveOutputBinding> outputs;
  std::vector<DaveSchedule> schedules;
  std::optional<DaveCrossTrack> cross_track;  // the input bound to DaveSource::CrossTrack
};

struct DaveMLModel {
  // The control law is sampled once per integration step (zero-order hold, as a flight computer
  // runs): its Controls outputs are held in the discrete state (StateLayout::daveml_law), k over
  // the control block's Control outputs in order. false: evaluated continuously in every
  // derivative evaluation instead, and a continuous law's scheduled commands (the scenario's
  // steps) are held in the discrete state between steps (StateLayout::daveml_commands).
  bool sampled_law = false;
  std::optional<DaveBlock> control;     // evaluated first: writes Controls channels
  std::optional<DaveBlock> aero;        // replaces the native aero terms
  std::optional<DaveBlock> propulsion;  // adds to the native engines' thrust
};

}  // namespace fdmkit
