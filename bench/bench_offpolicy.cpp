// Off-policy update benchmarks of gail_vr_core (Google Benchmark), float32 as the learners train.
// Not a test: bench/run_offpolicy_bench.sh runs it next to bench/bench_torch_offpolicy.py (the
// same updates in PyTorch) and prints the comparison with the machine's limit.
//
// Cases (names are what run_offpolicy_bench.sh matches):
//   SacUpdate/h{64,256}/b256   one SacT<float>::update: twin critics, actor, temperature, targets
//   Td3Update/h{64,256}/b256   one Td3T<float>::update, averaged over the policy_delay cycle
//   Sgemm/n256                 C = A B, 256 x 256 x 256, Eigen float: the machine's matrix rate
// Obs 17, act 6 (half_cheetah), ReLU, hidden h x h. Each update case reports `flops`: the floating
// point operations of its matrix products, 2 B sum(s_l s_{l+1}) per forward pass of a network
// (layer sizes s), twice that per backward pass to the parameters and the input, once to the
// input alone:
//   SAC  actor 4 passes (forward at s', forward and backward at s), critics 12 (targets 2, the
//        twins' forward and backward 6, the actor's forward and backward to the action through
//        them 4)
//   TD3  actor 2.5 (target forward, half a forward and backward), critics 9 (targets 2, twins 6,
//        half of critic 1's forward and backward to the action 1)
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gail_vr/core/replay_buffer.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/core/sac.h"
#include "gail_vr/core/td3.h"

namespace {

using namespace gail_vr;

constexpr int kObs = 17, kAct = 6, kBatch = 256;

double weightsOf(const std::vector<int>& sizes) {
  double w = 0;
  for (size_t l = 0; l + 1 < sizes.size(); ++l) w += double(sizes[l]) * sizes[l + 1];
  return w;
}

ReplayBatch randomBatch(Rng& rng) {
  auto normal = [&](Eigen::Index r, Eigen::Index c, double scale) {
    Eigen::MatrixXf m(r, c);
    for (Eigen::Index j = 0; j < c; ++j)
      for (Eigen::Index i = 0; i < r; ++i) m(i, j) = float(scale * rng.normal());
    return m;
  };
  ReplayBatch b;
  b.obs = normal(kObs, kBatch, 1.0);
  b.next_obs = normal(kObs, kBatch, 1.0);
  b.actions = normal(kAct, kBatch, 0.5).array().tanh().matrix();
  b.rewards = normal(kBatch, 1, 1.0);
  b.terminated = Eigen::VectorXf::Zero(kBatch);
  b.truncated = Eigen::VectorXf::Zero(kBatch);
  return b;
}

const Eigen::VectorXd kLow = Eigen::VectorXd::Constant(kAct, -1.0), kHigh = Eigen::VectorXd::Constant(kAct, 1.0);

void sacUpdate(benchmark::State& state, int hidden) {
  Rng rng(1);
  SacConfig c;
  c.hidden = {hidden, hidden};
  Sac sac(kObs, kLow, kHigh, c, rng);
  const ReplayBatch batch = randomBatch(rng);
  sac.update(batch, rng);  // sizes the workspaces
  for (auto _ : state) benchmark::DoNotOptimize(sac.update(batch, rng));
  const double wa = weightsOf({kObs, hidden, hidden, 2 * kAct}), wq = weightsOf({kObs + kAct, hidden, hidden, 1});
  state.counters["flops"] = 2.0 * kBatch * (4 * wa + 12 * wq);
}

void td3Update(benchmark::State& state, int hidden) {
  Rng rng(1);
  Td3Config c;
  c.hidden = {hidden, hidden};
  Td3 td3(kObs, kLow, kHigh, c, rng);
  const ReplayBatch batch = randomBatch(rng);
  td3.update(batch, rng);
  td3.update(batch, rng);
  for (auto _ : state) benchmark::DoNotOptimize(td3.update(batch, rng));
  const double wa = weightsOf({kObs, hidden, hidden, kAct}), wq = weightsOf({kObs + kAct, hidden, hidden, 1});
  state.counters["flops"] = 2.0 * kBatch * (2.5 * wa + 9 * wq);
}

void sgemm(benchmark::State& state, int n) {
  const Eigen::MatrixXf A = Eigen::MatrixXf::Random(n, n), B = Eigen::MatrixXf::Random(n, n);
  Eigen::MatrixXf C(n, n);
  for (auto _ : state) {
    C.noalias() = A * B;
    benchmark::DoNotOptimize(C.data());
  }
  state.counters["flops"] = 2.0 * n * n * n;
}

}  // namespace

BENCHMARK_CAPTURE(sacUpdate, h64 / b256, 64)->Name("SacUpdate/h64/b256")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sacUpdate, h256 / b256, 256)->Name("SacUpdate/h256/b256")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(td3Update, h64 / b256, 64)->Name("Td3Update/h64/b256")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(td3Update, h256 / b256, 256)->Name("Td3Update/h256/b256")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sgemm, n256, 256)->Name("Sgemm/n256")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
