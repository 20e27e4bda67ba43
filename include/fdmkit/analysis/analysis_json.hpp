#pragma once
// JSON forms of linear models, transfer functions and modes: `fdmkit linearize --json`,
// `fdmkit modes --json` and the Python results' to_dict() all write these, so they give the same
// keys and numbers. Matrices are arrays of rows, complex numbers [re, im] pairs.
#include <complex>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "fdmkit/analysis/linearize.hpp"
#include "fdmkit/analysis/modes.hpp"

namespace fdmkit {

nlohmann::json matrix_to_json(const Eigen::MatrixXd& m);
nlohmann::json vector_to_json(const Eigen::VectorXd& v);
nlohmann::json complex_to_json(const std::vector<std::complex<double>>& v);

nlohmann::json linear_model_to_json(const LinearModel& m);
nlohmann::json transfer_function_to_json(const TransferFunction& tf);
nlohmann::json mode_to_json(const Mode& m);
nlohmann::json modes_to_json(const std::vector<Mode>& modes);

}  // namespace fdmkit
