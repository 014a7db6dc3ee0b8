// dagger: DAgger (Ross et al. 2011). The rollout acts through ExpertMixing, which wraps the
// policy: the expert labels every visited state and acts at a share beta_i = beta_decay^(i-1) of
// the steps of iteration i; DaggerUpdater clones the growing labelled dataset.
#include <cmath>

#include "gail_vr/core/algorithm.h"

namespace gail_vr {

namespace {
class ExpertMixing : public ActionSource {
public:
  // expert must outlive this.
  ExpertMixing(std::unique_ptr<ActionSource> learner, ExpertPolicy& expert, const Eigen::VectorXd& low,
               const Eigen::VectorXd& high, double beta_decay)
      : learner_(std::move(learner)), expert_(expert), low_(low), high_(high), beta_decay_(beta_decay) {}

  void beginRollout(int64_t iteration, RolloutBuffer& rollout, IterationStats& stats) override {
    share_ = std::pow(beta_decay_, double(iteration - 1));
    stats.expert_share = share_;
    if (rollout.expert_actions.cols() != rollout.size()) rollout.expert_actions.setZero(low_.size(), rollout.size());
  }

  void act(const Eigen::MatrixXd& raw_obs, const Eigen::MatrixXd& norm_obs, Rng& rng, RolloutBuffer& rollout,
           Eigen::Index c0, Eigen::MatrixXd& actions) override {
    learner_->act(raw_obs, norm_obs, rng, rollout, c0, actions);
    const Eigen::Index n = raw_obs.cols();
    expert_.act(raw_obs, labels_);
    if (labels_.rows() != actions.rows() || labels_.cols() != n)
      throw std::runtime_error("the expert answered " + std::to_string(labels_.rows()) + "x" +
                               std::to_string(labels_.cols()) + " actions for " + std::to_string(n) +
                               " states, expected " + std::to_string(actions.rows()) + "x" + std::to_string(n));
    labels_ = labels_.cwiseMax(low_.replicate(1, n)).cwiseMin(high_.replicate(1, n));
    rollout.expert_actions.middleCols(c0, n) = labels_;
    for (Eigen::Index j = 0; j < n; ++j)
      if (rng.uniform() < share_) actions.col(j) = labels_.col(j);
  }

private:
  std::unique_ptr<ActionSource> learner_;
  ExpertPolicy& expert_;
  Eigen::VectorXd low_, high_;
  double beta_decay_, share_ = 1.0;
  Eigen::MatrixXd labels_;
};
}  // namespace

AlgorithmRecipe daggerRecipe() {
  AlgorithmRecipe r;
  r.name = "dagger";
  r.summary = "DAgger: behaviour cloning on visited states labelled by an expert policy";
  r.needs_expert = true;
  r.learns_from_rewards = false;
  r.section = "dagger";
  r.validate = [](const TrainerConfig& c) {
    if (c.bc.epochs != 0)
      throw std::invalid_argument(
          "invalid trainer config: bc.epochs must be 0 for dagger (its behaviour-cloning steps are dagger.updates "
          "per iteration)");
  };
  r.reward = [](TrainerParts&) { return std::make_unique<EnvironmentReward>(); };  // monitored only
  r.updater = [](TrainerParts& p) {
    return std::make_unique<DaggerUpdater>(p.config, p.demos->obs, p.demos->actions, p.obs_norm,
                                           p.policy.net().numParams());
  };
  r.actions = [](TrainerParts& p) -> std::unique_ptr<ActionSource> {
    return std::make_unique<ExpertMixing>(std::make_unique<PolicyActions>(p.policy), *p.expert, p.env.actionLow(),
                                          p.env.actionHigh(), p.config.dagger.beta_decay);
  };
  return r;
}

}  // namespace gail_vr
