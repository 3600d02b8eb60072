// Driver of scripts/bench_floating.sh: a floating base's generated C (inverse dynamics and inertia matrix,
// compiled separately with gcc -O2) against Pinocchio's rnea and crba on a free-flyer model
// (pinocchio::JointModelFreeFlyer), the same random states (unit quaternions), one run each interleaved;
// checks that tau and H agree.
//
//   floating_bench URDF ITERS RUNS
//
// Build with -DSYMDYN_HEADER='"x.h"' -DSYMDYN_ID=<prefix>_inverse_dynamics -DSYMDYN_H=<prefix>_inertia_matrix.
// Prints one line: RESULT NV SYMDYN_ID_NS PIN_RNEA_NS SYMDYN_H_NS PIN_CRBA_NS MAX_REL_TAU_DIFF MAX_REL_H_DIFF
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include SYMDYN_HEADER

namespace pin = pinocchio;
static volatile double sink;

template <class F> static double ns_per_call(long iters, F f) {
  auto t0 = std::chrono::steady_clock::now();
  f(iters);
  auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / (double)iters;
}

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char **argv) {
  if (argc < 4) return 2;
  const long iters = std::stol(argv[2]);
  const int runs = std::stoi(argv[3]);
  pin::Model model;
  pin::urdf::buildModel(argv[1], pin::JointModelFreeFlyer(), model);
  pin::Data data(model);
  const int nq = (int)model.nq, nv = (int)model.nv;
  if (nq != nv + 1) {
    std::fprintf(stderr, "floating_bench: a joint with nq != nv besides the free-flyer\n");
    return 1;
  }
  const int pool = 256;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::VectorXd> q(pool, Eigen::VectorXd(nq)), v(pool, Eigen::VectorXd(nv)), a(pool, Eigen::VectorXd(nv));
  for (int s = 0; s < pool; ++s) {
    for (int i = 0; i < nq; ++i) q[s][i] = u(rng);
    double w[4], n = 0;
    for (double &x : w) { x = g(rng); n += x * x; }
    for (int i = 0; i < 4; ++i) q[s][3 + i] = w[i] / std::sqrt(n);
    for (int i = 0; i < nv; ++i) { v[s][i] = u(rng); a[s][i] = u(rng); }
  }
  // agreement (row-major H from symdyn, Pinocchio's upper triangle)
  std::vector<double> tau(nv), H(nv * nv);
  double dt = 0, dh = 0;
  for (int s = 0; s < pool; ++s) {
    SYMDYN_ID(q[s].data(), v[s].data(), a[s].data(), tau.data());
    const Eigen::VectorXd &pt = pin::rnea(model, data, q[s], v[s], a[s]);
    double sc = 1e-12;
    for (int i = 0; i < nv; ++i) sc = std::max(sc, std::fabs(pt[i]));
    for (int i = 0; i < nv; ++i) dt = std::max(dt, std::fabs(tau[i] - pt[i]) / sc);
    SYMDYN_H(q[s].data(), H.data());
    const Eigen::MatrixXd &pm = pin::crba(model, data, q[s]);
    double sm = 1e-12;
    for (int i = 0; i < nv; ++i) for (int j = i; j < nv; ++j) sm = std::max(sm, std::fabs(pm(i, j)));
    for (int i = 0; i < nv; ++i) for (int j = i; j < nv; ++j) dh = std::max(dh, std::fabs(H[i * nv + j] - pm(i, j)) / sm);
  }
  std::vector<double> t_id, t_rnea, t_h, t_crba;
  for (int r = 0; r < runs; ++r) {
    t_id.push_back(ns_per_call(iters, [&](long n) {
      double acc = 0;
      for (long it = 0, s = 0; it < n; ++it) {
        SYMDYN_ID(q[s].data(), v[s].data(), a[s].data(), tau.data());
        acc += tau[0];
        if (++s == pool) s = 0;
      }
      sink = acc;
    }));
    t_rnea.push_back(ns_per_call(iters, [&](long n) {
      double acc = 0;
      for (long it = 0, s = 0; it < n; ++it) {
        acc += pin::rnea(model, data, q[s], v[s], a[s])[0];
        if (++s == pool) s = 0;
      }
      sink = acc;
    }));
    t_h.push_back(ns_per_call(iters, [&](long n) {
      double acc = 0;
      for (long it = 0, s = 0; it < n; ++it) {
        SYMDYN_H(q[s].data(), H.data());
        acc += H[0];
        if (++s == pool) s = 0;
      }
      sink = acc;
    }));
    t_crba.push_back(ns_per_call(iters, [&](long n) {
      double acc = 0;
      for (long it = 0, s = 0; it < n; ++it) {
        acc += pin::crba(model, data, q[s])(0, 0);
        if (++s == pool) s = 0;
      }
      sink = acc;
    }));
  }
  std::printf("RESULT %d %.1f %.1f %.1f %.1f %.2e %.2e\n", nv, median(t_id), median(t_rnea), median(t_h), median(t_crba), dt, dh);
  return 0;
}
