// Simulator throughput (not a test): env-steps/s of MujocoVecEnv on 1 and 2 threads against a
// bare MuJoCo loop on the same model, for hopper, half_cheetah and walker2d. Prints one table;
// medians of 5 runs. Usage: bench_vec_env MODEL_DIR [seconds_per_run]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gail_vr/sim/mujoco_vec_env.h"

using namespace gail_vr;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The bare loop a hand-written C++ env would be: random ctrl, frame_skip x mj_step, copy
// qpos/qvel out, reset (mj_resetData + mj_forward) when the task's health check fails or after
// 1000 steps. No task abstraction, no validation, no threads.
double bareLoop(const mjModel* m, const std::string& task, int frame_skip, double seconds) {
  mjData* d = mj_makeData(m);
  Rng rng(1);
  std::vector<double> obs(size_t(m->nq + m->nv));
  long steps = 0;
  int episode = 0;
  mj_forward(m, d);
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 256; ++k) {
      for (int i = 0; i < m->nu; ++i) d->ctrl[i] = rng.uniform(-1, 1);
      for (int f = 0; f < frame_skip; ++f) mj_step(m, d);
      std::copy(d->qpos, d->qpos + m->nq, obs.begin());
      std::copy(d->qvel, d->qvel + m->nv, obs.begin() + m->nq);
      ++steps;
      const double z = d->qpos[1], angle = d->qpos[2];
      const bool unhealthy = (task == "hopper" && (z <= 0.7 || std::abs(angle) >= 0.2)) ||
                             (task == "walker2d" && (z <= 0.8 || z >= 2.0 || std::abs(angle) >= 1.0));
      if (unhealthy || ++episode >= 1000) {
        mj_resetData(m, d);
        mj_forward(m, d);
        episode = 0;
      }
    }
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  mj_deleteData(d);
  return double(steps) / elapsed;
}

double vecEnvLoop(const SimConfig& c, double seconds) {
  MujocoVecEnv env(c);
  Rng rng(1);
  Eigen::MatrixXd obs, act(env.actDim(), env.numEnvs());
  StepResult s;
  env.reset(obs);
  long steps = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 64; ++k) {
      for (Eigen::Index i = 0; i < act.size(); ++i) act.data()[i] = rng.uniform(-1, 1);
      env.step(act, s);
      steps += env.numEnvs();
    }
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return double(steps) / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MODEL_DIR [seconds_per_run]\n", argv[0]);
    return 2;
  }
  const std::string model_dir = argv[1];
  const double seconds = argc > 2 ? std::atof(argv[2]) : 1.0;
  const int runs = 5;
  std::printf("%-13s %12s %14s %14s %14s %9s %9s\n", "task", "bare [st/s]", "vec 1x1", "vec 8 envs 1t", "vec 8 envs 2t",
              "1t/bare", "2t/1t");
  for (const std::string task : {"hopper", "half_cheetah", "walker2d"}) {
    SimConfig c;
    c.task = task;
    c.model_dir = model_dir;
    MujocoVecEnv probe(c);
    const int frame_skip = int(std::lround(probe.info().dt / probe.model()->opt.timestep));
    std::vector<double> bare, one, eight1, eight2;
    for (int r = 0; r < runs; ++r) {
      bare.push_back(bareLoop(probe.model().get(), task, frame_skip, seconds));
      c.num_envs = 1;
      c.num_threads = 1;
      one.push_back(vecEnvLoop(c, seconds));
      c.num_envs = 8;
      eight1.push_back(vecEnvLoop(c, seconds));
      c.num_threads = 2;
      eight2.push_back(vecEnvLoop(c, seconds));
    }
    const double b = median(bare), o = median(one), e1 = median(eight1), e2 = median(eight2);
    std::printf("%-13s %12.0f %14.0f %14.0f %14.0f %9.2f %9.2f\n", task.c_str(), b, o, e1, e2, e1 / b, e2 / e1);
  }
  return 0;
}
