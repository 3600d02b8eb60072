// Pinocchio side of scripts/bench_rnea.sh: load a URDF (fixed base: the root link is the world, no
// free-flyer), evaluate and time pinocchio::rnea over a pool of states given by the C driver.
// Compiled once (g++ -O3 with the pin wheel's compile definitions); C ABI so the driver can be plain C.
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <vector>

namespace pin = pinocchio;

struct PinBench {
  pin::Model model;
  pin::Data *data = nullptr;
  std::vector<Eigen::VectorXd> q, v, a;
};

extern "C" {

volatile double pin_sink;

// Returns a handle, or null with a message on stderr. *nv = number of velocity DOF (= nq required).
void *pin_load(const char *urdf, int *nv) {
  try {
    auto *b = new PinBench;
    pin::urdf::buildModel(urdf, b->model);
    if (b->model.nq != b->model.nv) {
      std::fprintf(stderr, "pin_rnea: %s: nq=%d != nv=%d (continuous/planar joints); not supported by this bench\n",
                   urdf, (int)b->model.nq, (int)b->model.nv);
      delete b;
      return nullptr;
    }
    b->data = new pin::Data(b->model);
    *nv = (int)b->model.nv;
    return b;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "pin_rnea: %s: %s\n", urdf, e.what());
    return nullptr;
  }
}

// Joint names in Pinocchio's DOF order, for the driver to check against symdyn's order.
const char *pin_joint_name(void *h, int dof) {
  auto *b = static_cast<PinBench *>(h);
  for (pin::JointIndex j = 1; j < (pin::JointIndex)b->model.njoints; ++j)
    if (b->model.idx_vs[j] == dof) return b->model.names[j].c_str();
  return "?";
}

// Copy the driver's pools (k states, row-major k x nv) into Eigen vectors.
void pin_set_states(void *h, int k, const double *q, const double *dq, const double *ddq) {
  auto *b = static_cast<PinBench *>(h);
  const int n = (int)b->model.nv;
  b->q.assign(k, Eigen::VectorXd(n));
  b->v.assign(k, Eigen::VectorXd(n));
  b->a.assign(k, Eigen::VectorXd(n));
  for (int s = 0; s < k; ++s)
    for (int i = 0; i < n; ++i) {
      b->q[s][i] = q[s * n + i];
      b->v[s][i] = dq[s * n + i];
      b->a[s][i] = ddq[s * n + i];
    }
}

// tau of state s.
void pin_tau(void *h, int s, double *tau) {
  auto *b = static_cast<PinBench *>(h);
  const Eigen::VectorXd &t = pin::rnea(b->model, *b->data, b->q[s], b->v[s], b->a[s]);
  for (int i = 0; i < (int)b->model.nv; ++i) tau[i] = t[i];
}

// ns per call of pinocchio::rnea over iters calls cycling through the pool.
double pin_time(void *h, long iters) {
  auto *b = static_cast<PinBench *>(h);
  const int k = (int)b->q.size();
  double acc = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (long it = 0, s = 0; it < iters; ++it) {
    const Eigen::VectorXd &t = pin::rnea(b->model, *b->data, b->q[s], b->v[s], b->a[s]);
    acc += t[0];
    if (++s == k) s = 0;
  }
  auto t1 = std::chrono::steady_clock::now();
  pin_sink = acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / (double)iters;
}

}  // extern "C"
