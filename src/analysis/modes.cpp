#include "fdmkit/analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

// GCC 12 reports a false "may be used uninitialized" inside Eigen's EigenSolver kernels.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#pragma GCC diagnostic pop

namespace fdmkit {
namespace {

using cd = std::complex<double>;

// |lambda| below this times the balanced matrix's norm is zero: 70 sqrt(eps), far above the split
// of a double root by round-off and far below flight modes. The bundled aircraft's balanced norms
// are 4 (737) to 30 (Aerosonde), so zero is below 4e-6 .. 3e-5 /s; their slowest modes are above
// 6.7e-4 /s (the Aerosonde's altitude mode).
constexpr double kZeroRootRelTol = 1e-6;

// Infinity norm of A after diagonal balancing (Parlett & Reinsch, powers of 2): the similarity
// keeps the eigenvalues but removes the scale of the state units (m against rad), so the norm
// measures the dynamics, not that u0 = 230 m/s multiplies theta in alt'.
double balanced_norm(Eigen::MatrixXd B) {
  const int n = static_cast<int>(B.rows());
  for (bool changed = true, first = true; changed || first; first = false) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      const double c = B.col(i).cwiseAbs().sum() - std::abs(B(i, i));
      const double r = B.row(i).cwiseAbs().sum() - std::abs(B(i, i));
      if (!(c > 0.0 && r > 0.0)) continue;
      double f = 1.0;
      const double target = std::sqrt(r / c);
      while (f < target / 2.0) f *= 2.0;
      while (f > 2.0 * target) f /= 2.0;
      if (f != 1.0 && (c * f + r / f) < 0.95 * (c + r)) {
        B.col(i) *= f;
        B.row(i) /= f;
        changed = true;
      }
    }
  }
  return B.cwiseAbs().rowwise().sum().maxCoeff();
}

enum class Group { Longitudinal, Lateral, Other };

Group group_of(const std::string& s) {
  if (s == "u_mps" || s == "w_mps" || s == "q_radps" || s == "theta_rad" || s == "quat_y" || s == "alt_m")
    return Group::Longitudinal;
  if (s == "v_mps" || s == "p_radps" || s == "r_radps" || s == "phi_rad" || s == "psi_rad" || s == "quat_x" ||
      s == "quat_z")
    return Group::Lateral;
  return Group::Other;
}

int order(const std::string& kind) {
  static const char* k[] = {"short_period", "phugoid", "altitude", "dutch_roll", "roll_subsidence", "spiral", "other", "neutral"};
  for (int i = 0; i < 8; ++i)
    if (kind == k[i]) return i;
  return 8;
}

void set_timing(Mode& md, cd l) {
  const double mag = std::abs(l);
  md.eigenvalue = l;
  md.oscillatory = l.imag() != 0.0;
  md.natural_frequency_radps = mag;
  md.damping_ratio = mag > 0.0 ? -l.real() / mag : 0.0;
  if (md.oscillatory) md.period_s = 2.0 * std::numbers::pi / l.imag();
  if (l.real() < 0.0) md.time_to_half_s = std::log(2.0) / -l.real();
  if (l.real() > 0.0) md.time_to_double_s = std::log(2.0) / l.real();
  if (!md.oscillatory && l.real() != 0.0) md.time_constant_s = -1.0 / l.real();
}

}  // namespace

std::vector<Mode> modes(const LinearModel& m) {
  const int n = static_cast<int>(m.A.rows());
  std::vector<Mode> out;
  if (n == 0) return out;
  // Pure integrators (nothing depends on them: heading and position on a flat Earth) are neutral
  // modes of their own; they are taken out so the eigenvectors of the rest stay well conditioned.
  const double scale = std::max(1.0, m.A.cwiseAbs().maxCoeff());
  std::vector<int> keep;
  for (int k = 0; k < n; ++k) {
    double col = 0.0;
    for (int i = 0; i < n; ++i)
      if (i != k) col = std::max(col, std::abs(m.A(i, k)));
    if (col <= 1e-9 * scale && std::abs(m.A(k, k)) <= 1e-9 * scale) {
      Mode md;
      md.kind = "neutral";
      set_timing(md, cd(0.0, 0.0));
      md.dominant_states.push_back({m.state_names[k], 1.0, 0.0});
      out.push_back(md);
    } else {
      keep.push_back(k);
    }
  }
  const int r = static_cast<int>(keep.size());
  if (r > 0) {
    Eigen::MatrixXd Ar(r, r);
    for (int a = 0; a < r; ++a)
      for (int b = 0; b < r; ++b) Ar(a, b) = m.A(keep[a], keep[b]);
    Eigen::EigenSolver<Eigen::MatrixXd> es(Ar);
    const Eigen::VectorXcd lam = es.eigenvalues();
    const Eigen::MatrixXcd R = es.eigenvectors();
    const Eigen::MatrixXcd L = R.inverse();  // rows: left eigenvectors
    // A multiple root at zero (a Jordan block) is split by round-off: an error e |A| in the
    // matrix moves a double root by about sqrt(e) |A| (2e-8 |A| at machine precision, more from
    // a finite-difference Jacobian). So "zero" is judged against the matrix, not against 1.
    const double zero_tol = kZeroRootRelTol * std::max(1.0, balanced_norm(Ar));

    struct Raw {
      Mode mode;
      double lon = 0, lat = 0;
      std::vector<double> part;
    };
    std::vector<Raw> raw;
    for (int i = 0; i < r; ++i) {
      // A root within round-off of zero is a zero (each member of a split pair counts once, so a
      // double root gives two neutral modes whichever way it split).
      const bool zero = std::abs(lam[i]) < zero_tol;
      const cd l = zero ? cd(0.0, 0.0) : lam[i];
      if (!zero && l.imag() < 0.0) continue;  // EigenSolver gives exact conjugate pairs; keep Im > 0
      Raw w;
      set_timing(w.mode, l);
      // Participation factors |r_k l_k| (scale-free), normalised to sum 1.
      w.part.resize(r);
      double sum = 0.0;
      for (int k = 0; k < r; ++k) sum += (w.part[k] = std::abs(R(k, i) * L(i, k)));
      if (sum > 0.0)
        for (double& p : w.part) p /= sum;
      for (int k = 0; k < r; ++k) {
        const Group g = group_of(m.state_names[keep[k]]);
        if (g == Group::Longitudinal) w.lon += w.part[k];
        if (g == Group::Lateral) w.lat += w.part[k];
      }
      std::vector<int> idx(r);
      for (int k = 0; k < r; ++k) idx[k] = k;
      std::sort(idx.begin(), idx.end(), [&](int a, int b) { return w.part[a] > w.part[b]; });
      const int top = idx[0];
      for (int k : idx) {
        if (w.part[k] < 0.1 * w.part[top]) break;
        const cd ratio = std::abs(R(top, i)) > 0.0 ? R(k, i) / R(top, i) : cd(1.0);
        w.mode.dominant_states.push_back({m.state_names[keep[k]], w.part[k], std::arg(ratio) * 180.0 / std::numbers::pi});
      }
      if (zero) w.mode.kind = "neutral";  // set_timing(0) gave no period and no times
      raw.push_back(std::move(w));
    }
    auto part_of = [&](const Raw& w, const char* name) {
      for (int k = 0; k < r; ++k)
        if (m.state_names[keep[k]] == name) return w.part[k];
      return 0.0;
    };
    std::vector<Raw*> lat_real;
    for (Raw& w : raw) {
      Mode& md = w.mode;
      if (!md.kind.empty()) continue;
      if (w.lon >= w.lat) {
        const double pu = part_of(w, "u_mps"), pw = part_of(w, "w_mps"), ph = part_of(w, "alt_m");
        if (!md.oscillatory && ph > std::max(pu, pw) && ph >= 0.3) md.kind = "altitude";
        else md.kind = pu > pw ? "phugoid" : "short_period";
      } else if (md.oscillatory) {
        md.kind = "dutch_roll";
      } else {
        lat_real.push_back(&w);
      }
    }
    std::sort(lat_real.begin(), lat_real.end(),
              [](Raw* a, Raw* b) { return a->mode.natural_frequency_radps > b->mode.natural_frequency_radps; });
    for (std::size_t i = 0; i < lat_real.size(); ++i) {
      std::string& k = lat_real[i]->mode.kind;
      if (lat_real.size() == 1) k = lat_real[i]->mode.natural_frequency_radps > 1.0 ? "roll_subsidence" : "spiral";
      else if (i == 0) k = "roll_subsidence";
      else if (i + 1 == lat_real.size()) k = "spiral";
      else k = "other";
    }
    for (Raw& w : raw) out.push_back(std::move(w.mode));
  }
  std::stable_sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) {
    if (order(a.kind) != order(b.kind)) return order(a.kind) < order(b.kind);
    return a.natural_frequency_radps > b.natural_frequency_radps;
  });
  return out;
}

}  // namespace fdmkit
