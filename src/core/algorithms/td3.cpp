// td3: TD3 (td3.h) on the environment's reward, in the replay loop (off_policy_trainer.h): it
// explores with Gaussian noise of td3.exploration_noise on its squashed action.
#include <algorithm>
#include <cmath>

#include "gail_vr/core/action_scale.h"
#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/td3.h"

namespace gail_vr {

namespace {
class Td3Learner : public OffPolicyLearner {
public:
  explicit Td3Learner(const LearnerParts& p)
      : low_(p.low),
        high_(p.high),
        policy_obs_dim_(p.policy_obs_dim),
        noise_(p.config.td3.exploration_noise),
        lr_(p.config.td3.actor_optimizer.learning_rate),
        td3_(p.obs_dim, low_, high_, configured(p), p.rng),
        scale_(low_, high_, "td3") {}

  void explore(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    Eigen::MatrixXf squashed = td3_.actor().forward(obs).array().tanh().matrix();
    for (Eigen::Index j = 0; j < squashed.cols(); ++j)
      for (Eigen::Index i = 0; i < squashed.rows(); ++i)
        squashed(i, j) = float(std::clamp(double(squashed(i, j)) + noise_ * rng.normal(), -1.0, 1.0));
    actions = scale_.toEnv(squashed);
  }
  void update(const ReplayBatch& batch, Rng& rng, OffPolicyStats& sums) override {
    const Td3Stats s = td3_.update(batch, rng);
    sums.q1 += s.q1, sums.q2 += s.q2, sums.critic_loss += s.critic_loss, sums.actor_loss += s.actor_loss;
  }
  Eigen::MatrixXf tdErrors(const ReplayBatch& batch, Rng& rng) override {
    return gail_vr::tdErrors(td3_.critics(), batch, td3_.tdTargets(batch, rng));
  }
  double advantageVariance(const ReplayBatch& batch) override {
    return gail_vr::advantageVariance(td3_.critics(), batch, meanActions(batch.obs));
  }
  Eigen::MatrixXf meanActions(const Eigen::MatrixXf& obs) override { return td3_.act(obs); }
  // Sampled actions of the saved policy: the exploration noise's std, before the squashing.
  GaussianPolicy exportPolicy() const override {
    return squashedPolicy(td3_.actor(), policy_obs_dim_, int(low_.size()), low_, high_,
                          std::log(std::max(noise_, 1e-6)));
  }
  bool finite() const override {
    return td3_.actor().params().allFinite() && td3_.critics().net(0).params().allFinite() &&
           td3_.critics().net(1).params().allFinite();
  }
  double actorLearningRate() const override { return lr_; }
  void save(Checkpoint& ck) const override { td3_.save(ck, "td3"); }
  void load(const Checkpoint& ck) override { td3_.load(ck, "td3"); }

private:
  // The run's gamma, and the absorbing indicator's row when the observations carry it.
  static Td3Config configured(const LearnerParts& p) {
    Td3Config t = p.config.td3;
    t.gamma = p.config.gamma;
    t.absorbing_row = p.obs_dim > p.policy_obs_dim ? p.policy_obs_dim : -1;
    return t;
  }
  Eigen::VectorXd low_, high_;
  int policy_obs_dim_;
  double noise_, lr_;
  Td3 td3_;
  ActionScaleT<float> scale_;
};
}  // namespace

AlgorithmRecipe td3Recipe() {
  AlgorithmRecipe r = offPolicyRecipe("td3", "TD3: twin delayed DDPG on the environment's reward (replay loop)");
  r.validate = [](const TrainerConfig& c) {
    validateReplayLoop(c);
    c.td3.validate();
  };
  r.learner = [](const LearnerParts& p) { return std::make_unique<Td3Learner>(p); };
  return r;
}

std::unique_ptr<OffPolicyLearner> makeTd3Learner(const LearnerParts& p) { return std::make_unique<Td3Learner>(p); }

}  // namespace gail_vr
