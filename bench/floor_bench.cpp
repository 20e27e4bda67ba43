// The floor: a hand-written RK4 step of the NESC sphere's physics (ECI translation, attitude
// quaternion, J2 gravitation, US 1976 density below 20 km, drag on the Earth-relative air), with
// nothing general in it: no model, no layout, no outputs. fdmkit's sphere step is reported as a
// ratio to it, measured in the same binary and run (BM_SphereStepOverFloor).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace {

using Vec13 = std::array<double, 13>;

// The NESC constants of scenarios/nesc/atmos_06.toml.
constexpr double kA = 20925646.99508 * 0.3048, kInvF = 298.257223563, kGM = 3.9860048010688544e14;
constexpr double kOmega = 7.292115e-5, kJ2 = 1.08262982e-3;
constexpr double kCdSOverM = 0.1 * 0.1963495 * 0.3048 * 0.3048 / 14.593902937206364;

// US 1976 density in the troposphere and the lower stratosphere (what the case flies through).
double density(double h) {
  constexpr double r0 = 6356766.0;  // geopotential altitude
  const double z = r0 * h / (r0 + h);
  if (z < 11000.0) {
    const double t = 288.15 - 0.0065 * z;
    return 1.225 * std::pow(t / 288.15, 4.255876113);
  }
  return 0.36391765 * std::exp(-(z - 11000.0) / 6341.6222);
}

// Geodetic height by Bowring's closed form (one step: mm-accurate below 1000 km).
double height(double x, double y, double z) {
  constexpr double f = 1.0 / kInvF, b = kA * (1.0 - f), e2 = f * (2.0 - f), ep2 = e2 / (1.0 - e2);
  const double p = std::hypot(x, y);
  const double th = std::atan2(z * kA, p * b);
  const double s = std::sin(th), c = std::cos(th);
  const double lat = std::atan2(z + ep2 * b * s * s * s, p - e2 * kA * c * c * c);
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double n = kA / std::sqrt(1.0 - e2 * sl * sl);
  return p * cl + z * sl - kA * kA / n;
}

void rates(const Vec13& s, Vec13& d) {
  const double x = s[0], y = s[1], z = s[2];
  const double r2 = x * x + y * y + z * z, r = std::sqrt(r2);
  const double k = 1.5 * kJ2 * kA * kA / r2, zz = 5.0 * z * z / r2;
  const double g = -kGM / (r2 * r);
  // Air at rest relative to the Earth: v - omega x r.
  const double vx = s[3] + kOmega * y, vy = s[4] - kOmega * x, vz = s[5];
  const double v = std::sqrt(vx * vx + vy * vy + vz * vz);
  const double drag = -0.5 * density(height(x, y, z)) * v * kCdSOverM;
  d[0] = s[3]; d[1] = s[4]; d[2] = s[5];
  d[3] = g * x * (1.0 + k * (1.0 - zz)) + drag * vx;
  d[4] = g * y * (1.0 + k * (1.0 - zz)) + drag * vy;
  d[5] = g * z * (1.0 + k * (3.0 - zz)) + drag * vz;
  const double qw = s[6], qx = s[7], qy = s[8], qz = s[9], p = s[10], q = s[11], rr = s[12];
  d[6] = 0.5 * (-qx * p - qy * q - qz * rr);
  d[7] = 0.5 * (qw * p + qy * rr - qz * q);
  d[8] = 0.5 * (qw * q + qz * p - qx * rr);
  d[9] = 0.5 * (qw * rr + qx * q - qy * p);
  d[10] = d[11] = d[12] = 0.0;  // a sphere: no moments, equal inertias
}

void rk4(Vec13& s, double dt) {
  Vec13 k1, k2, k3, k4, t;
  rates(s, k1);
  for (int i = 0; i < 13; ++i) t[i] = s[i] + 0.5 * dt * k1[i];
  rates(t, k2);
  for (int i = 0; i < 13; ++i) t[i] = s[i] + 0.5 * dt * k2[i];
  rates(t, k3);
  for (int i = 0; i < 13; ++i) t[i] = s[i] + dt * k3[i];
  rates(t, k4);
  for (int i = 0; i < 13; ++i) s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  const double n = 1.0 / std::sqrt(s[6] * s[6] + s[7] * s[7] + s[8] * s[8] + s[9] * s[9]);
  for (int i = 6; i < 10; ++i) s[i] *= n;
}

Vec13 floor_start() {
  Vec13 s{};
  s[0] = kA + 30000.0 * 0.3048;  // 30,000 ft over 0 N 0 E, at rest on the Earth
  s[4] = kOmega * s[0];
  s[6] = 1.0;
  return s;
}

void BM_FloorSphereRk4Step(benchmark::State& st) {
  Vec13 s = floor_start();
  for (auto _ : st) {
    rk4(s, 0.005);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_FloorSphereRk4Step);

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// fdmkit's sphere step over the floor's, each the median CPU time per step of 15 interleaved
// blocks of 20,000 steps (interleaved so that a noisy neighbour slows both alike).
void BM_SphereStepOverFloor(benchmark::State& st) {
  fdmkit::Scenario sc = fdmkit::prepare(fdmkit::load_scenario(std::string(FDMKIT_SOURCE_DIR_BENCH) + "/scenarios/nesc/atmos_06.toml"));
  sc.output.file.clear();
  constexpr int kBlocks = 15, kSteps = 20000;
  double ratio = 0.0, fdmkit_us = 0.0, floor_us = 0.0;
  for (auto _ : st) {
    std::vector<double> a, b;
    for (int k = 0; k < kBlocks; ++k) {
      fdmkit::Simulation sim(sc);
      double t0 = cpu_seconds();
      for (int i = 0; i < kSteps; ++i) sim.step();
      a.push_back((cpu_seconds() - t0) / kSteps);
      benchmark::DoNotOptimize(sim.state());
      Vec13 s = floor_start();
      t0 = cpu_seconds();
      for (int i = 0; i < kSteps; ++i) rk4(s, 0.005);
      b.push_back((cpu_seconds() - t0) / kSteps);
      benchmark::DoNotOptimize(s);
    }
    std::nth_element(a.begin(), a.begin() + kBlocks / 2, a.end());
    std::nth_element(b.begin(), b.begin() + kBlocks / 2, b.end());
    fdmkit_us = 1e6 * a[kBlocks / 2];
    floor_us = 1e6 * b[kBlocks / 2];
    ratio = fdmkit_us / floor_us;
  }
  st.counters["fdmkit_step_us"] = fdmkit_us;
  st.counters["floor_step_us"] = floor_us;
  st.counters["ratio"] = ratio;
}
BENCHMARK(BM_SphereStepOverFloor)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
