#include "fdmkit/model/table.hpp"

#include <algorithm>

namespace fdmkit {

Table::Table(std::vector<std::vector<double>> breakpoints, std::vector<double> values)
    : dims_(static_cast<int>(breakpoints.size())), values_(std::move(values)) {
  for (int d = 0; d < dims_; ++d) breakpoints_[d] = std::move(breakpoints[d]);
  std::size_t stride = 1;
  for (int d = dims_ - 1; d >= 0; --d) {
    stride_[d] = stride;
    stride *= breakpoints_[d].size();
  }
}

double Table::lookup(const double* x, bool& clamped, std::uint32_t* hint) const {
  std::array<std::size_t, kMaxDims> lo{};
  std::array<double, kMaxDims> frac{};
  std::array<bool, kMaxDims> single{};  // a single breakpoint: no upper corner along d
  for (int d = 0; d < dims_; ++d) {
    const auto& bp = breakpoints_[d];
    const std::size_t n = bp.size();
    double xd = x[d];
    if (n == 1) {  // a single breakpoint: the table is constant along this input
      lo[d] = 0;
      frac[d] = 0.0;
      single[d] = true;
      continue;
    }
    if (!(xd >= bp.front())) {  // also catches NaN, which then reads the first edge
      clamped = true;
      xd = bp.front();
    } else if (xd > bp.back()) {
      clamped = true;
      xd = bp.back();
    }
    // The cell: the last breakpoint <= xd, at most the one before the last.
    std::size_t i = hint ? hint[d] : n;
    if (!(i <= n - 2 && bp[i] <= xd && (i == n - 2 || xd < bp[i + 1]))) {
      const auto it = std::upper_bound(bp.begin(), bp.end(), xd);
      i = std::clamp<std::size_t>(static_cast<std::size_t>(it - bp.begin()), 1, n - 1) - 1;
      if (hint) hint[d] = static_cast<std::uint32_t>(i);
    }
    lo[d] = i;
    frac[d] = (xd - bp[i]) / (bp[i + 1] - bp[i]);
  }
  // Sum over the 2^dims corners of the cell.
  double result = 0.0;
  const int corners = 1 << dims_;
  for (int c = 0; c < corners; ++c) {
    double w = 1.0;
    std::size_t idx = 0;
    bool skip = false;
    for (int d = 0; d < dims_; ++d) {
      const bool upper = (c >> d) & 1;
      if (upper && single[d]) {
        skip = true;
        break;
      }
      w *= upper ? frac[d] : 1.0 - frac[d];
      idx += (lo[d] + (upper ? 1 : 0)) * stride_[d];
    }
    if (!skip && w != 0.0) result += w * values_[idx];
  }
  return result;
}

}  // namespace fdmkit
