// Linear models, transfer functions and modes as JSON (analysis_json.hpp): one writer for the
// command line and the Python bindings.
#include "fdmkit/analysis/analysis_json.hpp"

namespace fdmkit {

using nlohmann::json;

json matrix_to_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (int k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(row);
  }
  return rows;
}

json vector_to_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json complex_to_json(const std::vector<std::complex<double>>& v) {
  json a = json::array();
  for (const auto& c : v) a.push_back({c.real(), c.imag()});
  return a;
}

json linear_model_to_json(const LinearModel& m) {
  return {{"states", m.state_names}, {"inputs", m.input_names}, {"outputs", m.output_names},
          {"A", matrix_to_json(m.A)}, {"B", matrix_to_json(m.B)}, {"C", matrix_to_json(m.C)},
          {"D", matrix_to_json(m.D)}, {"x0", vector_to_json(m.x0)}, {"u0", vector_to_json(m.u0)},
          {"y0", vector_to_json(m.y0)}, {"xdot0", vector_to_json(m.xdot0)},
          {"attitude", m.attitude == AttitudeForm::Euler ? "euler" : "quaternion"}};
}

json transfer_function_to_json(const TransferFunction& tf) {
  return {{"input", tf.input}, {"output", tf.output}, {"numerator", tf.numerator},
          {"denominator", tf.denominator}, {"zeros", complex_to_json(tf.zeros)},
          {"poles", complex_to_json(tf.poles)}, {"gain", tf.gain}};
}

json mode_to_json(const Mode& m) {
  auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json j = {{"kind", m.kind}, {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
            {"oscillatory", m.oscillatory}, {"natural_frequency_radps", m.natural_frequency_radps},
            {"damping_ratio", m.damping_ratio}};
  j["period_s"] = optional(m.period_s);
  j["time_to_half_s"] = optional(m.time_to_half_s);
  j["time_to_double_s"] = optional(m.time_to_double_s);
  j["time_constant_s"] = optional(m.time_constant_s);
  json d = json::array();
  for (const auto& c : m.dominant_states)
    d.push_back({{"state", c.state}, {"participation", c.participation}, {"phase_deg", c.phase_deg}});
  j["dominant_states"] = d;
  return j;
}

json modes_to_json(const std::vector<Mode>& modes) {
  json a = json::array();
  for (const Mode& m : modes) a.push_back(mode_to_json(m));
  return a;
}

}  // namespace fdmkit
