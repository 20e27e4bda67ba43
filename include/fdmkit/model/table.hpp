#pragma once
// Gridded tables of 1 to 4 dimensions with multilinear interpolation, clamped at the edges.
// Breakpoints and values are flat arrays compiled once; a look-up allocates nothing.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdmkit {

class Table {
 public:
  static constexpr int kMaxDims = 4;

  Table() = default;
  // breakpoints[d] must be strictly increasing (length >= 1); values are row-major with the
  // last dimension fastest. The caller validates (the loaders do, with file and line).
  Table(std::vector<std::vector<double>> breakpoints, std::vector<double> values);

  int dims() const { return dims_; }
  std::size_t size(int d) const { return breakpoints_[d].size(); }
  const std::vector<double>& breakpoints(int d) const { return breakpoints_[d]; }
  const std::vector<double>& values() const { return values_; }

  // Interpolates at x[0..dims-1]. Sets `clamped` to true if any input was outside its
  // breakpoints (the value is then taken at the nearest edge).
  double lookup(const double* x, bool& clamped) const { return lookup(x, clamped, nullptr); }
  // The same, starting each input's search at hint[d] (the cell found last, dims() entries kept
  // by the caller, any value valid) and leaving the cell found there: the same result, fewer
  // comparisons when the inputs move little between calls.
  double lookup(const double* x, bool& clamped, std::uint32_t* hint) const;

 private:
  int dims_ = 0;
  std::array<std::vector<double>, kMaxDims> breakpoints_{};
  std::array<std::size_t, kMaxDims> stride_{};
  std::vector<double> values_;
};

}  // namespace fdmkit
