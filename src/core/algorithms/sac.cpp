// sac: soft actor-critic (sac.h) on the environment's reward, in the replay loop
// (off_policy_trainer.h): it explores with its own samples.
#include "gail_vr/core/sac.h"
#include "gail_vr/core/algorithm.h"

#include <cmath>

namespace gail_vr {

namespace {
class SacLearner : public OffPolicyLearner {
public:
  explicit SacLearner(const LearnerParts& p)
      : low_(p.low),
        high_(p.high),
        policy_obs_dim_(p.policy_obs_dim),
        lr_(p.config.sac.actor_optimizer.learning_rate),
        sac_(p.obs_dim, low_, high_, configured(p), p.rng) {}

  void explore(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    sac_.actor().sample(obs, rng, actions, log_probs_);
  }
  void update(const ReplayBatch& batch, Rng& rng, OffPolicyStats& sums) override {
    const SacStats s = sac_.update(batch, rng);
    sums.q1 += s.q1, sums.q2 += s.q2, sums.critic_loss += s.critic_loss, sums.actor_loss += s.actor_loss;
    sums.alpha += s.alpha, sums.entropy += s.entropy;
  }
  Eigen::MatrixXf tdErrors(const ReplayBatch& batch, Rng& rng) override {
    return gail_vr::tdErrors(sac_.critics(), batch, sac_.tdTargets(batch, rng));
  }
  double advantageVariance(const ReplayBatch& batch) override {
    return gail_vr::advantageVariance(sac_.critics(), batch, meanActions(batch.obs));
  }
  Eigen::MatrixXf meanActions(const Eigen::MatrixXf& obs) override { return sac_.actor().mean(obs); }
  // Sampled actions of the saved policy draw around the mean with std 0.1 (before the squashing):
  // SAC's spread depends on the state, the file's is one per action.
  GaussianPolicy exportPolicy() const override {
    return squashedPolicy(sac_.actor().net(), policy_obs_dim_, int(low_.size()), low_, high_, std::log(0.1));
  }
  bool finite() const override {
    return sac_.actor().net().params().allFinite() && sac_.critic(0).params().allFinite() &&
           sac_.critic(1).params().allFinite() && std::isfinite(sac_.alpha());
  }
  double actorLearningRate() const override { return lr_; }
  void save(Checkpoint& ck) const override { sac_.save(ck, "sac"); }
  void load(const Checkpoint& ck) override { sac_.load(ck, "sac"); }

private:
  // The run's gamma, and the absorbing indicator's row when the observations carry it.
  static SacConfig configured(const LearnerParts& p) {
    SacConfig s = p.config.sac;
    s.gamma = p.config.gamma;
    s.absorbing_row = p.obs_dim > p.policy_obs_dim ? p.policy_obs_dim : -1;
    return s;
  }
  Eigen::VectorXd low_, high_;
  int policy_obs_dim_;
  double lr_;
  Sac sac_;
  Eigen::VectorXf log_probs_;
};
}  // namespace

AlgorithmRecipe sacRecipe() {
  AlgorithmRecipe r = offPolicyRecipe("sac", "SAC: soft actor-critic on the environment's reward (replay loop)");
  r.validate = [](const TrainerConfig& c) {
    validateReplayLoop(c);
    c.sac.validate();
  };
  r.learner = [](const LearnerParts& p) { return std::make_unique<SacLearner>(p); };
  return r;
}

std::unique_ptr<OffPolicyLearner> makeSacLearner(const LearnerParts& p) { return std::make_unique<SacLearner>(p); }

}  // namespace gail_vr
