// Pinocchio side of scripts/bench_motion.sh: load a URDF (fixed base), evaluate and time
// pinocchio::computeRNEADerivatives and pinocchio::aba over a pool of states given by the C driver.
// Compiled once (g++ -O3 with the pin wheel's compile definitions); C ABI so the driver can be plain C.
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <vector>

namespace pin = pinocchio;

struct PinMotion {
  pin::Model model;
  pin::Data *data = nullptr;
  std::vector<Eigen::VectorXd> q, v, a, tau;
  Eigen::MatrixXd dq, dv, da;
};

extern "C" {

volatile double pinm_sink;

void *pinm_load(const char *urdf, int *nv) {
  try {
    auto *b = new PinMotion;
    pin::urdf::buildModel(urdf, b->model);
    if (b->model.nq != b->model.nv) {
      std::fprintf(stderr, "pin_motion: %s: nq=%d != nv=%d; not supported by this bench\n", urdf,
                   (int)b->model.nq, (int)b->model.nv);
      delete b;
      return nullptr;
    }
    b->data = new pin::Data(b->model);
    const int n = (int)b->model.nv;
    b->dq = Eigen::MatrixXd::Zero(n, n);
    b->dv = Eigen::MatrixXd::Zero(n, n);
    b->da = Eigen::MatrixXd::Zero(n, n);
    *nv = n;
    return b;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "pin_motion: %s: %s\n", urdf, e.what());
    return nullptr;
  }
}

const char *pinm_joint_name(void *h, int dof) {
  auto *b = static_cast<PinMotion *>(h);
  for (pin::JointIndex j = 1; j < (pin::JointIndex)b->model.njoints; ++j)
    if (b->model.idx_vs[j] == dof) return b->model.names[j].c_str();
  return "?";
}

void pinm_set_states(void *h, int k, const double *q, const double *dq, const double *ddq, const double *tau) {
  auto *b = static_cast<PinMotion *>(h);
  const int n = (int)b->model.nv;
  b->q.assign(k, Eigen::VectorXd(n));
  b->v.assign(k, Eigen::VectorXd(n));
  b->a.assign(k, Eigen::VectorXd(n));
  b->tau.assign(k, Eigen::VectorXd(n));
  for (int s = 0; s < k; ++s)
    for (int i = 0; i < n; ++i) {
      b->q[s][i] = q[s * n + i];
      b->v[s][i] = dq[s * n + i];
      b->a[s][i] = ddq[s * n + i];
      b->tau[s][i] = tau[s * n + i];
    }
}

// dtau/dq and dtau/dv of state s, row-major n x n each.
void pinm_derivatives(void *h, int s, double *dtau_dq, double *dtau_dv) {
  auto *b = static_cast<PinMotion *>(h);
  const int n = (int)b->model.nv;
  pin::computeRNEADerivatives(b->model, *b->data, b->q[s], b->v[s], b->a[s], b->dq, b->dv, b->da);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      dtau_dq[i * n + j] = b->dq(i, j);
      dtau_dv[i * n + j] = b->dv(i, j);
    }
}

void pinm_aba(void *h, int s, double *ddq) {
  auto *b = static_cast<PinMotion *>(h);
  const Eigen::VectorXd &a = pin::aba(b->model, *b->data, b->q[s], b->v[s], b->tau[s]);
  for (int i = 0; i < (int)b->model.nv; ++i) ddq[i] = a[i];
}

double pinm_time_derivatives(void *h, long iters) {
  auto *b = static_cast<PinMotion *>(h);
  const int k = (int)b->q.size();
  double acc = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (long it = 0, s = 0; it < iters; ++it) {
    pin::computeRNEADerivatives(b->model, *b->data, b->q[s], b->v[s], b->a[s], b->dq, b->dv, b->da);
    acc += b->dq(0, 0);
    if (++s == k) s = 0;
  }
  auto t1 = std::chrono::steady_clock::now();
  pinm_sink = acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / (double)iters;
}

double pinm_time_aba(void *h, long iters) {
  auto *b = static_cast<PinMotion *>(h);
  const int k = (int)b->q.size();
  double acc = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (long it = 0, s = 0; it < iters; ++it) {
    const Eigen::VectorXd &a = pin::aba(b->model, *b->data, b->q[s], b->v[s], b->tau[s]);
    acc += a[0];
    if (++s == k) s = 0;
  }
  auto t1 = std::chrono::steady_clock::now();
  pinm_sink = acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / (double)iters;
}

}  // extern "C"
