// Learner micro-benchmarks of gail_vr_core (Google Benchmark), all in double precision with the
// library as it is. Not a test: bench/run_bench.sh runs it next to bench/bench_torch.py (the same
// shapes in PyTorch) and prints the comparison table.
//
// Cases (names are what run_bench.sh matches against bench_torch.py):
//   MlpForward/h{64,100}/b{64,256,2048}          17 -> h -> h -> 6, tanh, forward only
//   MlpForwardBackward/h{64,100}/b{64,256,2048}  zeroGrad + forward + backward(dOut = ones)
//   PpoEpoch/h64/n2048                           one Ppo::update epoch, 32 minibatches of 64
//   DiscEpoch/gail/h100/n2048                    4 Discriminator::step of 512 expert + 512 policy
//   DiscEpoch/gail_gp/h100/n2048                 the same with gp_coef = 10 (double backprop)
//
// The PPO and discriminator cases restore the parameters and optimizer moments before every
// iteration (outside the timed region), so every iteration times the same work.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <numeric>
#include <string>
#include <vector>

#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/ppo.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/core/rollout.h"

namespace {

using gail_vr::Activation;
using gail_vr::Mlp;
using gail_vr::Rng;

constexpr int kObs = 17;  // half_cheetah
constexpr int kAct = 6;

Eigen::MatrixXd randomNormal(Eigen::Index rows, Eigen::Index cols, Rng& rng, double mean = 0.0, double stddev = 1.0) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = mean + stddev * rng.normal();
  return m;
}

Mlp makeMlp(int hidden, Rng& rng) {
  Mlp net({kObs, hidden, hidden, kAct}, Activation::Tanh);
  net.initOrthogonal(rng, std::sqrt(2.0), 1.0);
  return net;
}

// --- MLP ----------------------------------------------------------------------------------------

void mlpForward(benchmark::State& state, int hidden, int batch) {
  Rng rng(1);
  Mlp net = makeMlp(hidden, rng);
  const Eigen::MatrixXd X = randomNormal(kObs, batch, rng);
  net.forward(X);  // sizes the workspace
  for (auto _ : state) {
    const Eigen::MatrixXd& out = net.forward(X);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * batch);
}

void mlpForwardBackward(benchmark::State& state, int hidden, int batch) {
  Rng rng(2);
  Mlp net = makeMlp(hidden, rng);
  const Eigen::MatrixXd X = randomNormal(kObs, batch, rng);
  const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(kAct, batch);  // d sum(out) / d out
  net.forward(X);
  net.backward(ones);
  for (auto _ : state) {
    net.zeroGrad();
    net.forward(X);
    net.backward(ones);
    benchmark::DoNotOptimize(net.grad().data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * batch);
}

// --- PPO ----------------------------------------------------------------------------------------

void ppoEpoch(benchmark::State& state) {
  constexpr int kSteps = 2048;
  Rng rng(3);
  gail_vr::GaussianPolicy policy(kObs, kAct, {64, 64}, Activation::Tanh);
  policy.init(rng);
  Mlp value({kObs, 64, 64, 1}, Activation::Tanh);
  value.initOrthogonal(rng, std::sqrt(2.0), 1.0);
  const gail_vr::OptimizerConfig opt_config{gail_vr::OptimizerType::Adam, 3e-4, 0.9, 0.999, 0.99, 1e-5};
  gail_vr::Optimizer policy_opt(opt_config, policy.net().numParams());
  gail_vr::Optimizer value_opt(opt_config, value.numParams());

  // A random rollout whose log-probabilities are (up to a little noise) those of the policy that
  // drew the actions, so the PPO ratios stay near 1 as in a real update.
  gail_vr::RolloutBuffer buffer(1, kSteps, kObs, kAct);
  buffer.obs = randomNormal(kObs, kSteps, rng);
  policy.sample(buffer.obs, rng, buffer.actions, buffer.log_probs);
  buffer.env_actions = buffer.actions;
  for (Eigen::Index i = 0; i < buffer.size(); ++i) {
    buffer.log_probs[i] += 0.01 * rng.normal();
    buffer.values[i] = rng.normal();
    buffer.advantages[i] = rng.normal();
    buffer.returns[i] = buffer.values[i] + buffer.advantages[i];
  }

  gail_vr::PpoConfig config;
  config.epochs = 1;
  config.minibatches = 32;
  gail_vr::Ppo ppo(config);
  ppo.update(policy, value, policy_opt, value_opt, buffer, rng);  // warm-up: sizes the workspaces

  const Eigen::VectorXd policy0 = policy.net().params(), value0 = value.params();
  const gail_vr::Optimizer policy_opt0 = policy_opt, value_opt0 = value_opt;
  for (auto _ : state) {
    state.PauseTiming();
    policy.net().params() = policy0;
    value.params() = value0;
    policy_opt = policy_opt0;
    value_opt = value_opt0;
    state.ResumeTiming();
    const gail_vr::PpoStats stats = ppo.update(policy, value, policy_opt, value_opt, buffer, rng);
    benchmark::DoNotOptimize(stats);
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}

// --- Discriminator ------------------------------------------------------------------------------

void discEpoch(benchmark::State& state, double gp_coef) {
  constexpr int kSamples = 2048, kMinibatches = 4;
  constexpr int kIn = kObs + kAct;
  Rng rng(4);
  gail_vr::DiscriminatorConfig config;  // BCE, 100x100 tanh, Adam 3e-4
  config.loss = gail_vr::DiscriminatorLoss::Bce;
  config.hidden = {100, 100};
  config.activation = Activation::Tanh;
  config.gp_coef = gp_coef;
  gail_vr::Discriminator disc(kIn, config, rng);
  // Expert and policy samples from different distributions, as in a real run.
  const Eigen::MatrixXd expert = randomNormal(kIn, kSamples, rng, 0.5, 1.0);
  const Eigen::MatrixXd policy = randomNormal(kIn, kSamples, rng, 0.0, 1.0);

  // One epoch of Discriminator::update, as a trainer runs it: shuffled policy minibatches, each
  // with expert columns drawn at random, one step per minibatch.
  auto epoch = [&] { return disc.update(expert, policy, 1, kMinibatches, rng).loss; };
  epoch();  // warm-up: sizes the workspaces

  const Eigen::VectorXd params0 = disc.net().params();
  const gail_vr::Optimizer opt0 = disc.optimizer();
  for (auto _ : state) {
    state.PauseTiming();
    disc.net().params() = params0;
    disc.optimizer() = opt0;
    state.ResumeTiming();
    benchmark::DoNotOptimize(epoch());
  }
  state.SetItemsProcessed(state.iterations() * 2 * kSamples);
}

void registerAll() {
  for (int h : {64, 100})
    for (int b : {64, 256, 2048}) {
      const std::string suffix = "/h" + std::to_string(h) + "/b" + std::to_string(b);
      benchmark::RegisterBenchmark(("MlpForward" + suffix).c_str(), mlpForward, h, b)->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("MlpForwardBackward" + suffix).c_str(), mlpForwardBackward, h, b)
          ->Unit(benchmark::kMicrosecond);
    }
  benchmark::RegisterBenchmark("PpoEpoch/h64/n2048", ppoEpoch)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("DiscEpoch/gail/h100/n2048", discEpoch, 0.0)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("DiscEpoch/gail_gp/h100/n2048", discEpoch, 10.0)->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
