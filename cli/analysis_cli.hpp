#pragma once
// Shared by `fdmkit trim`, `linearize`, `modes` and `stability`: the operating point of a
// scenario (its [trim] section, or straight and level at its initial airspeed), and the JSON and
// text forms of trims, linear models and modes.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "fdmkit/analysis/linearize.hpp"
#include "fdmkit/analysis/modes.hpp"
#include "fdmkit/analysis/trim.hpp"
#include "fdmkit/analysis/trim_json.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/trim_toml.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit::cli {

using nlohmann::json;

struct OperatingPoint {
  Scenario scenario;
  TrimRequest request;
  bool from_section = false;  // the scenario's [trim]; otherwise straight and level at [initial]
  TrimResult trim;
};

inline OperatingPoint trim_operating_point(const std::string& path) {
  auto [s, req] = load_scenario_with_trim(path);
  OperatingPoint op;
  op.from_section = req.has_value();
  op.request = req ? *req : default_trim_request(s);
  op.trim = trim_scenario(s, op.request);
  op.scenario = std::move(s);
  return op;
}

inline std::string source_note(const OperatingPoint& op) {
  if (op.from_section) return "trim from the scenario's [trim] section";
  return fmt::format("no [trim] section: straight and level at the initial airspeed {:.3f} m/s (TAS), altitude {:.1f} m",
                     op.request.airspeed, op.request.alt_msl_m.value_or(0.0));
}

inline json trim_json(const TrimResult& t) { return trim_to_json(t); }

inline json matrix_json(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (int i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (int k = 0; k < M.cols(); ++k) row.push_back(M(i, k));
    rows.push_back(row);
  }
  return rows;
}

inline json vector_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

inline json complex_json(const std::vector<std::complex<double>>& v) {
  json a = json::array();
  for (const auto& c : v) a.push_back({c.real(), c.imag()});
  return a;
}

inline json linear_json(const LinearModel& m) {
  return {{"states", m.state_names}, {"inputs", m.input_names}, {"outputs", m.output_names},
          {"A", matrix_json(m.A)}, {"B", matrix_json(m.B)}, {"C", matrix_json(m.C)}, {"D", matrix_json(m.D)},
          {"x0", vector_json(m.x0)}, {"u0", vector_json(m.u0)}, {"y0", vector_json(m.y0)},
          {"xdot0", vector_json(m.xdot0)},
          {"attitude", m.attitude == AttitudeForm::Euler ? "euler" : "quaternion"}};
}

inline json tf_json(const TransferFunction& tf) {
  return {{"input", tf.input}, {"output", tf.output}, {"numerator", tf.numerator},
          {"denominator", tf.denominator}, {"zeros", complex_json(tf.zeros)}, {"poles", complex_json(tf.poles)},
          {"gain", tf.gain}};
}

inline json modes_json(const std::vector<Mode>& ms) {
  json a = json::array();
  for (const Mode& m : ms) {
    json j = {{"kind", m.kind}, {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
              {"oscillatory", m.oscillatory}, {"natural_frequency_radps", m.natural_frequency_radps},
              {"damping_ratio", m.damping_ratio}};
    j["period_s"] = m.period_s ? json(*m.period_s) : json(nullptr);
    j["time_to_half_s"] = m.time_to_half_s ? json(*m.time_to_half_s) : json(nullptr);
    j["time_to_double_s"] = m.time_to_double_s ? json(*m.time_to_double_s) : json(nullptr);
    j["time_constant_s"] = m.time_constant_s ? json(*m.time_constant_s) : json(nullptr);
    json d = json::array();
    for (const auto& c : m.dominant_states) d.push_back({{"state", c.state}, {"participation", c.participation}, {"phase_deg", c.phase_deg}});
    j["dominant_states"] = d;
    a.push_back(j);
  }
  return a;
}

inline void print_modes_table(const std::vector<Mode>& ms) {
  fmt::print("{:<16} {:>22} {:>10} {:>8} {:>9} {:>9} {:>9}  {}\n", "mode", "eigenvalue (1/s)", "wn_radps", "zeta",
             "period_s", "t_half_s", "t_dbl_s", "participation");
  auto opt = [](const std::optional<double>& v) { return v ? fmt::format("{:9.3f}", *v) : std::string(9, '-'); };
  for (const Mode& m : ms) {
    std::string dom;
    for (const auto& c : m.dominant_states) dom += fmt::format("{}{} {:.2f}", dom.empty() ? "" : ", ", c.state, c.participation);
    const std::string ev = m.oscillatory ? fmt::format("{:.5f} +-{:.5f}i", m.eigenvalue.real(), m.eigenvalue.imag())
                                         : fmt::format("{:.5f}", m.eigenvalue.real());
    fmt::print("{:<16} {:>22} {:>10.5f} {:>8.4f} {} {} {}  {}\n", m.kind, ev, m.natural_frequency_radps,
               m.damping_ratio, opt(m.period_s), opt(m.time_to_half_s), opt(m.time_to_double_s), dom);
  }
}

inline void write_json_file(const std::string& path, const json& j) {
  std::ofstream f(path);
  if (!f) throw RunError("cannot write " + path);
  f << j.dump(2) << "\n";
  if (!f) throw RunError("cannot write " + path);
}

inline Subset parse_subset(const std::string& s) {
  if (s == "full") return Subset::Full;
  if (s == "longitudinal") return Subset::Longitudinal;
  if (s == "lateral") return Subset::Lateral;
  throw ModelError("", 0, "--subset", "expected full, longitudinal or lateral, got '" + s + "'");
}

}  // namespace fdmkit::cli
