#include "fdmkit/nav/strapdown.hpp"

namespace fdmkit {
namespace {

struct Rate {
  Vec3 p_dot, v_dot;
  Eigen::Vector4d q_dot;  // w, x, y, z
};

Quat as_quat(const Eigen::Vector4d& c) { return Quat(c[0], c[1], c[2], c[3]); }
Eigen::Vector4d coeffs(const Quat& q) { return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()); }

Rate rate(const Vec3& v_N, const Eigen::Vector4d& qc, const ImuSample& m, const StrapdownFrame& fr) {
  const Quat q = as_quat(qc);
  const Mat3 R_NB = q.normalized().toRotationMatrix();
  // Gyros read w_IB; the frame turns with the Earth: w_NB = w_IB - w_IE.
  const Vec3 w_NB_B = m.w_IB_B - R_NB.transpose() * fr.w_IE_N;
  const Quat dq = q * Quat(0.0, w_NB_B.x(), w_NB_B.y(), w_NB_B.z());
  Rate r;
  r.p_dot = v_N;
  r.v_dot = R_NB * m.f_B + fr.g_N - 2.0 * fr.w_IE_N.cross(v_N);
  r.q_dot = 0.5 * coeffs(dq);
  return r;
}

ImuSample lerp(const ImuSample& a, const ImuSample& b, double s) {
  return {a.f_B + s * (b.f_B - a.f_B), a.w_IB_B + s * (b.w_IB_B - a.w_IB_B)};
}

}  // namespace

std::vector<InertialState> strapdown(const InertialState& x0, const std::vector<double>& times,
                                     const std::vector<ImuSample>& imu, const StrapdownFrame& fr) {
  std::vector<InertialState> out;
  out.reserve(times.size());
  out.push_back(x0);
  Vec3 p = x0.p_N, v = x0.v_N;
  Eigen::Vector4d q = coeffs(x0.q_NB.normalized());
  for (std::size_t k = 0; k + 1 < times.size() && k + 1 < imu.size(); ++k) {
    const double h = times[k + 1] - times[k];
    const ImuSample m0 = imu[k], mh = lerp(imu[k], imu[k + 1], 0.5), m1 = imu[k + 1];
    const Rate k1 = rate(v, q, m0, fr);
    const Rate k2 = rate(v + 0.5 * h * k1.v_dot, q + 0.5 * h * k1.q_dot, mh, fr);
    const Rate k3 = rate(v + 0.5 * h * k2.v_dot, q + 0.5 * h * k2.q_dot, mh, fr);
    const Rate k4 = rate(v + h * k3.v_dot, q + h * k3.q_dot, m1, fr);
    p += h / 6.0 * (k1.p_dot + 2.0 * k2.p_dot + 2.0 * k3.p_dot + k4.p_dot);
    v += h / 6.0 * (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot);
    q += h / 6.0 * (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot);
    q.normalize();
    out.push_back({p, v, as_quat(q)});
  }
  return out;
}

}  // namespace fdmkit
