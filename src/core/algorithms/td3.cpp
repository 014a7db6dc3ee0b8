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
  Td3Learner(const TrainerConfig& c, const VecEnv& env, Rng& rng)
      : low_(env.actionLow()),
        high_(env.actionHigh()),
        noise_(c.td3.exploration_noise),
        lr_(c.td3.actor_optimizer.learning_rate),
        td3_(env.obsDim(), low_, high_, withGamma(c), rng),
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
  // Sampled actions of the saved policy: the exploration noise's std, before the squashing.
  GaussianPolicy exportPolicy() const override {
    return squashedPolicy(td3_.actor(), int(low_.size()), low_, high_, std::log(std::max(noise_, 1e-6)));
  }
  bool finite() const override {
    return td3_.actor().params().allFinite() && td3_.critics().net(0).params().allFinite() &&
           td3_.critics().net(1).params().allFinite();
  }
  double actorLearningRate() const override { return lr_; }
  void save(Checkpoint& ck) const override { td3_.save(ck, "td3"); }
  void load(const Checkpoint& ck) override { td3_.load(ck, "td3"); }

private:
  static Td3Config withGamma(const TrainerConfig& c) {
    Td3Config t = c.td3;
    t.gamma = c.gamma;
    return t;
  }
  Eigen::VectorXd low_, high_;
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
  r.learner = [](const TrainerConfig& c, const VecEnv& env, Rng& rng) {
    return std::make_unique<Td3Learner>(c, env, rng);
  };
  return r;
}

}  // namespace gail_vr
