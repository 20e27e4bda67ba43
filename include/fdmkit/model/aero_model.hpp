#pragma once
// The aerodynamic model: each coefficient is a sum of terms, and a term is a constant or a table
// in up to four variables, optionally multiplied by one or two variables. Stability derivatives
// (CL_alpha_per_rad = 5.61 becomes 5.61 * alpha_rad) and gridded tables compile to the same
// form, so the hot path is one loop with no strings and no virtual calls.
#include <array>
#include <vector>

#include "fdmkit/model/table.hpp"

namespace fdmkit {

// Variables a term can read. They are filled once per evaluation (AeroInputs).
enum class AeroVar : int {
  One,          // 1
  Alpha,        // rad
  Beta,         // rad
  AbsBeta,      // |beta|, rad
  Mach,
  AltMsl,       // m
  PHat,         // p b / (2 V), body rate relative to the air mass
  QHat,         // q c / (2 V)
  RHat,         // r b / (2 V)
  AlphaDotHat,  // alpha-dot c / (2 V)
  Elevator,     // rad
  Aileron,      // rad
  Rudder,       // rad
  Flap,         // rad
  Speedbrake,   // fraction
  Gear,         // fraction, 1 = down
  Count
};
inline constexpr int kAeroVarCount = static_cast<int>(AeroVar::Count);

// Coefficients: CL and CD act along and across the relative wind (lift in the body x-z plane),
// CY along body y; CX, CZ along body axes; Cl, Cm, Cn about body axes (or stability axes when the
// model says so).
enum class Coef : int { CL, CD, CY, CX, CZ, Cl, Cm, Cn, Count };
inline constexpr int kCoefCount = static_cast<int>(Coef::Count);

struct AeroTerm {
  Coef coef = Coef::CL;
  double scale = 1.0;
  int table = -1;                                  // index into AeroModel::tables, or -1
  std::array<AeroVar, Table::kMaxDims> inputs{};   // table inputs (in SI: rad, m)
  std::array<double, Table::kMaxDims> input_scale{1, 1, 1, 1};  // SI -> table units (e.g. rad->deg)
  AeroVar multiply_by = AeroVar::One;
  AeroVar multiply_by2 = AeroVar::One;
  bool static_lift = false;  // part of the lift curve that the stall model blends

  // True when the term's value depends on variable v (as a factor or a table input).
  bool reads(AeroVar v) const {
    if (multiply_by == v || multiply_by2 == v) return true;
    if (table >= 0)
      for (AeroVar in : inputs)
        if (in == v) return true;
    return false;
  }
};

// Optional stall: blend the attached lift curve into a flat plate, 2 sign(a) sin^2(a) cos(a),
// with the sigmoid of Beard & McLain (rate M, cut-off alpha0). alpha0 may depend on the flap
// (a 1-D table), and with hysteresis the flow, once separated (|alpha| > alpha0), reattaches only
// below alpha0 - hysteresis: the memory m in State::kAeroMemory (0 attached, 1 separated) moves
// the cut-off to alpha0 - m hysteresis (src/dynamics/aero_memory.cpp).
struct StallBlend {
  bool enabled = false;
  double rate = 50.0;    // M, 1/rad
  double alpha0 = 0.47;  // rad, with the flap at 0 when alpha0_flap_table is given
  int alpha0_flap_table = -1;   // index into AeroModel::tables: alpha0 (rad) over flap (rad), or -1
  double hysteresis = 0.0;      // rad; 0 = none
  double hysteresis_time_constant = 0.1;  // s, of the memory's first-order switch
};

// Optional ground effect on the attached lift and the polar's induced drag, from the height h of
// the wing over the ground and the span b (docs/aircraft-format.md, [aero.ground_effect]):
//   drag factor phi = (16 h/b)^2 / (1 + (16 h/b)^2)   (McCormick), or a table over h/b;
//   lift factor 1 / (1 - (1 - phi) k CL_alpha)       (lifting line with the downwash cut by phi),
//   or a table over h/b.
struct GroundEffect {
  bool enabled = false;
  std::array<double, 3> wing_B{0.0, 0.0, 0.0};  // point whose height counts, body axes, m
  double k_cl_alpha = 0.0;  // k CL_alpha of the closed-form lift factor
  int lift_table = -1;      // index into AeroModel::tables (input h/b), or -1: closed form
  int drag_table = -1;
};

// Optional drag polar on top of the terms: CD += k (CL - CL_min_drag)^2.
struct DragPolar {
  bool enabled = false;
  double k = 0.0;
  double cl_min_drag = 0.0;
};

struct AeroModel {
  std::vector<AeroTerm> terms;
  std::vector<Table> tables;
  StallBlend stall;
  DragPolar polar;
  GroundEffect ground_effect;
  bool moments_in_stability_axes = false;
  bool uses_alpha_dot = false;
};

}  // namespace fdmkit
