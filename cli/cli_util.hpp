#pragma once
// Small helpers shared by the subcommands.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fdmkit::cli {

inline void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

// A range check on a numeric option whose message reads "must be > 0 (got -5)"; main prints it
// as "--duration-s must be > 0 (got -5)". CLI11's PositiveNumber and Range print their bounds
// with %f, so an open upper bound became a 309-digit number.
//   lo, hi: the bounds (infinite for none); lo_open: lo itself is refused (x > lo, not x >= lo).
inline CLI::Validator number_in(double lo, double hi = std::numeric_limits<double>::infinity(), bool lo_open = false) {
  const auto num = [](double x) { return fmt::format("{:g}", x); };
  std::string want;
  if (std::isinf(hi)) want = (lo_open ? "> " : ">= ") + num(lo);
  else want = "in [" + num(lo) + ", " + num(hi) + "]";
  CLI::Validator v(
      [=](std::string& s) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(s.c_str(), &end);
        const bool number = !s.empty() && end == s.c_str() + s.size() && std::isfinite(x);
        if (!number) return "must be a number " + want + " (got '" + s + "')";
        if (x < lo || (lo_open && x == lo) || x > hi) return "must be " + want + " (got " + s + ")";
        return "";
      },
      want);
  return v;
}
inline CLI::Validator positive() { return number_in(0.0, std::numeric_limits<double>::infinity(), true); }
inline CLI::Validator non_negative() { return number_in(0.0); }

}  // namespace fdmkit::cli
