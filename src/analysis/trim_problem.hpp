#pragma once
// The trim problem of one request: unknowns, bounds, equations and the starting guess.
// Internal to src/analysis (trim.cpp builds it, trim_solve.cpp solves and diagnoses it).
#include <array>
#include <optional>
#include <vector>

#include "fdmkit/analysis/trim.hpp"

namespace fdmkit::detail {

enum class TrimVar : int { Alpha, Theta, Phi, TurnRate, Throttle, Elevator, Aileron, Rudder };
inline constexpr int kTrimVarCount = 8;
const char* trim_var_name(TrimVar v);
std::optional<Control> trim_var_control(TrimVar v);

struct TrimProblem {
  using VarArray = std::array<double, kTrimVarCount>;

  TrimProblem(const AircraftModel& model, const Environment& scenario_env, const TrimRequest& req);

  const AircraftModel& model;
  TrimRequest req;
  Environment env;         // flat analysis environment (the result's state and linear models)
  Environment earth_env;   // the scenario's own environment: the equations are solved in it
  bool round_earth = false;
  AtmosphereSample atm{};
  double V = 0, alt = 0, psi = 0, beta = 0, gravity = 9.80665;
  double gamma = 0;        // target air-relative flight path
  bool gamma_constrained = true;
  double pitch_rate = 0;   // theta-dot of a pull-up
  VarArray values{};       // every variable; the unknowns' entries are overwritten by the solver
  std::vector<TrimVar> unknowns;
  std::vector<int> equations;  // indices of the equations solved, into the full list of seven

  int residual_count() const;
  const char* residual_name(int i) const;
  void assemble(const VarArray& v, State& x, Controls& u, Vec3& v_AB_B) const;
  void residuals(const VarArray& v, Eigen::VectorXd& r, Evaluation* ev = nullptr) const;
  // The flat analysis state `x` placed on the round Earth: same geodetic point, NED attitude,
  // Earth-relative NED velocity and NED-relative body rates (initial_state adds the Earth and
  // transport rates).
  State on_round_earth(const State& x) const;
  Eigen::VectorXd pack(const VarArray& v) const;
  VarArray unpack(const Eigen::VectorXd& z) const;
  void bounds(bool relaxed, double alpha_max, Eigen::VectorXd& lo, Eigen::VectorXd& hi) const;
  double required_load_factor(double speed) const;
  VarArray initial_guess(const StallEstimate& stall) const;
};

// Lift coefficient (normal to the relative wind, from the aerodynamic force) at rates zero.
double lift_coefficient(const AircraftModel& m, double V, double alt, const AtmosphereSample& atm,
                        double alpha, const Controls& u);
// Elevator that zeroes the aerodynamic pitching moment about the CG (linear estimate), clamped.
double elevator_for_zero_pitching_moment(const AircraftModel& m, double V, double alt,
                                         const AtmosphereSample& atm, double alpha, Controls u);

// Trim at rest on the ground (src/analysis/trim_ground.cpp).
TrimResult solve_ground_trim(const AircraftModel& model, const Environment& scenario_env, const TrimRequest& req,
                             const TrimOptions& opt);

}  // namespace fdmkit::detail
