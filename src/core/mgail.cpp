#include "gail_vr/core/mgail.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "gail_vr/core/policy_io.h"

namespace gail_vr {

ForwardModel::ForwardModel(int obs_dim, int act_dim, const std::vector<int>& hidden, Activation activation,
                           const OptimizerConfig& optimizer, Rng& rng)
    : obs_dim_(obs_dim) {
  net_ = Mlp(layerSizes(obs_dim + act_dim, hidden, obs_dim), activation);
  net_.initOrthogonal(rng, std::sqrt(2.0), 1.0);
  optimizer_ = Optimizer(optimizer, net_.numParams());
}

Eigen::MatrixXd ForwardModel::predict(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions) {
  stackRows(obs, actions, x_);
  return obs + net_.forward(x_);  // the residual: a near-identity map is easy to learn
}

double ForwardModel::lossAndGradient(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                                     const Eigen::MatrixXd& next_obs) {
  const Eigen::MatrixXd diff = predict(obs, actions) - next_obs;
  net_.zeroGrad();
  net_.backward(2.0 / double(diff.size()) * diff);
  return diff.squaredNorm() / double(diff.size());
}

double ForwardModel::train(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::MatrixXd& next_obs,
                           int epochs, int minibatches, Rng& rng) {
  const Eigen::Index n = obs.cols(), mb = n / minibatches;
  if (mb < 1) throw std::invalid_argument("mgail.model_minibatches exceeds the rollout size");
  std::vector<Eigen::Index> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  Eigen::MatrixXd o, a, s;
  double mean = 0;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    rng.shuffle(order);
    mean = 0;
    for (int m = 0; m < minibatches; ++m) {
      const Eigen::Index* cols = order.data() + m * mb;
      gatherColumns(obs, cols, size_t(mb), o);
      gatherColumns(actions, cols, size_t(mb), a);
      gatherColumns(next_obs, cols, size_t(mb), s);
      mean += lossAndGradient(o, a, s) / minibatches;
      optimizer_.step(net_.params(), net_.grad());
    }
  }
  return mean;
}

void ForwardModel::vjp(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::MatrixXd& dnext,
                       Eigen::MatrixXd& dobs, Eigen::MatrixXd& dactions) {
  stackRows(obs, actions, x_);
  net_.forward(x_);
  Eigen::MatrixXd dx;
  net_.backward(dnext, &dx);
  dobs = dnext + dx.topRows(obs_dim_);
  dactions = dx.bottomRows(dx.rows() - obs_dim_);
}

double mgailPolicyLoss(GaussianPolicy& policy, Discriminator& disc, ForwardModel& model, const MgailChunks& chunks,
                       double gamma, const Eigen::VectorXd& low, const Eigen::VectorXd& high, bool straight_through,
                       TwinCriticT<double>* critic) {
  const int H = chunks.horizon();
  if (H == 0) return 0.0;
  const Eigen::Index C = chunks.obs[0].cols(), od = chunks.obs[0].rows();
  const Eigen::ArrayXd sigma = policy.logStd().array().exp();
  policy.net().zeroGrad();
  Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(od, C);  // dL/ds_{k+1}
  Eigen::MatrixXd x, dobs, dact, dmodel_obs, dmodel_act, dpolicy_obs;
  double loss = 0;
  for (int k = H - 1; k >= 0; --k) {
    const Eigen::MatrixXd& S = chunks.obs[size_t(k)];
    const Eigen::MatrixXd A = policy.mean(S) + (chunks.noise[size_t(k)].array().colwise() * sigma).matrix();
    const Eigen::MatrixXd clipped = A.cwiseMax(low.replicate(1, C)).cwiseMin(high.replicate(1, C));
    const double discount = std::pow(gamma, k) / double(C);
    Eigen::VectorXd coef(C);
    if (critic && k == H - 1) {  // the critic's value of the last step and beyond
      const Eigen::VectorXd q = critic->q(0, S, clipped);
      for (Eigen::Index c = 0; c < C; ++c) {
        coef[c] = -discount * chunks.valid[size_t(k)][c];
        loss += coef[c] * q[c];
      }
      critic->net(0).backward(coef.transpose(), &x, false);  // d(-w Q_1)/d[s; a], its parameters untouched
      dobs = x.topRows(od);
      dact = x.bottomRows(x.rows() - od);
    } else {  // the score log D = -softplus(-logit) and its input gradient (1 - D) dlogit/dx (mgail.h)
      stackRows(S, clipped, x);
      const Eigen::VectorXd z = disc.net().forward(x).row(0).transpose();
      const Eigen::MatrixXd& G = disc.net().inputGradient();
      for (Eigen::Index c = 0; c < C; ++c) {
        const double w = discount * chunks.valid[size_t(k)][c];
        loss += w * softplus(-z[c]);
        coef[c] = -w * sigmoid(-z[c]);
      }
      dobs = G.topRows(od) * coef.asDiagonal();
      dact = G.bottomRows(G.rows() - od) * coef.asDiagonal();
    }
    // The chain to the next step, where the episode goes on.
    if (k + 1 < H) {
      const Eigen::MatrixXd next = lambda * chunks.cont[size_t(k)].asDiagonal();
      model.vjp(S, clipped, next, dmodel_obs, dmodel_act);
      dobs += dmodel_obs;
      dact += dmodel_act;
    }
    if (!straight_through) dact.array() *= (A.array() == clipped.array()).cast<double>();
    // a = mu(s) + sigma eps: into the mean net (and on to s) and the log-std.
    policy.net().extraGrad() += ((dact.array() * chunks.noise[size_t(k)].array()).rowwise().sum() * sigma).matrix();
    policy.net().backward(dact, &dpolicy_obs);
    lambda = dobs + dpolicy_obs;
  }
  disc.net().zeroGrad();
  model.net().zeroGrad();
  return loss;
}

MgailUpdater::MgailUpdater(const TrainerConfig& config, const GaussianPolicy& policy, Discriminator& disc,
                           const RunningNormalizer& obs_norm, const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                           Rng& rng)
    : config_(config),
      disc_(disc),
      obs_norm_(obs_norm),
      low_(low),
      high_(high),
      policy_opt_(config.policy_optimizer, policy.net().numParams()),
      model_(policy.obsDim(), policy.actDim(), config.mgail.model_hidden, config.activation,
             config.mgail.model_optimizer, rng) {}

double MgailUpdater::schedule(double progress) {
  const double lr = scheduledRate(config_, config_.policy_optimizer, progress);
  policy_opt_.setLearningRate(lr);
  return lr;
}

void MgailUpdater::update(GaussianPolicy& policy, Mlp&, RolloutBuffer& rollout, Rng& rng, IterationStats& stats) {
  const MgailConfig& mc = config_.mgail;
  const int N = rollout.num_envs, T = rollout.num_steps, H = mc.horizon;
  // The rollout's states are normalized with the statistics the policy saw; its next states the same way.
  const Eigen::MatrixXd next = obs_norm_.normalize(rollout.raw_next_obs);
  stats.model_loss = model_.train(rollout.obs, rollout.env_actions, next, mc.model_epochs, mc.model_minibatches, rng);

  // The noise of each sampled action under the policy that sampled it (this one, not yet updated).
  const Eigen::ArrayXd sigma = policy.logStd().array().exp();
  const Eigen::MatrixXd noise = ((rollout.actions - policy.mean(rollout.obs)).array().colwise() / sigma).matrix();

  const int per_env = (T + H - 1) / H, C = N * per_env, cb = C / mc.minibatches;
  if (cb < 1) throw std::invalid_argument("mgail.minibatches exceeds the rollout's chunks");
  std::vector<int> order(static_cast<size_t>(C));
  std::iota(order.begin(), order.end(), 0);
  MgailChunks chunks;
  chunks.obs.resize(size_t(H));
  chunks.noise.resize(size_t(H));
  chunks.valid.resize(size_t(H));
  chunks.cont.resize(size_t(H));
  double loss_sum = 0, norm_sum = 0;
  int steps = 0;
  for (int epoch = 0; epoch < mc.epochs; ++epoch) {
    rng.shuffle(order);
    for (int m = 0; m < mc.minibatches; ++m) {
      for (int k = 0; k < H; ++k) {
        chunks.obs[size_t(k)].setZero(rollout.obs.rows(), cb);
        chunks.noise[size_t(k)].setZero(noise.rows(), cb);
        chunks.valid[size_t(k)].setZero(cb);
        chunks.cont[size_t(k)].setZero(cb);
      }
      for (int c = 0; c < cb; ++c) {
        const int id = order[size_t(m * cb + c)], e = id % N, t0 = (id / N) * H;
        for (int k = 0; k < H && t0 + k < T; ++k) {
          const Eigen::Index i = rollout.index(t0 + k, e);
          chunks.obs[size_t(k)].col(c) = rollout.obs.col(i);
          chunks.noise[size_t(k)].col(c) = noise.col(i);
          chunks.valid[size_t(k)][c] = 1.0;
          if (rollout.terminated[size_t(i)] || rollout.truncated[size_t(i)]) break;  // the chain ends with the episode
          chunks.cont[size_t(k)][c] = 1.0;
        }
      }
      loss_sum += mgailPolicyLoss(policy, disc_, model_, chunks, config_.gamma, low_, high_);
      norm_sum += clipGradNorm(policy.net().grad(), config_.ppo.max_grad_norm);
      policy_opt_.step(policy.net().params(), policy.net().grad());
      ++steps;
    }
  }
  stats.ppo.policy_loss = loss_sum / steps;
  stats.ppo.policy_grad_norm = norm_sum / steps;
  stats.ppo.entropy = policy.entropy();
}

void MgailUpdater::save(Checkpoint& ck) const {
  putOptimizer(ck, "policy_opt", policy_opt_);
  ck.put("mgail_model", model_.net().params());
  putOptimizer(ck, "mgail_model_opt", model_.optimizer());
}

void MgailUpdater::load(const Checkpoint& ck) {
  getOptimizer(ck, "policy_opt", policy_opt_);
  model_.net().params() = ck.get("mgail_model", model_.net().numParams());
  getOptimizer(ck, "mgail_model_opt", model_.optimizer());
}

}  // namespace gail_vr
