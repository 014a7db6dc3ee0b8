#include "gail_vr/core/trainer.h"

#include "gail_vr/core/policy_io.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gail_vr {

Trainer::Trainer(const TrainerConfig& config, VecEnv& env, const Demonstrations* demos, uint64_t seed,
                 ExpertPolicy* expert)
    : config_(config), recipe_(findAlgorithm(config.algorithm)), env_(env), demos_(demos), rng_(seed) {
  config_.validate();
  const int N = env.numEnvs(), od = env.obsDim(), ad = env.actDim();
  if (recipe_.needs_demonstrations) {
    if (!demos_ || demos_->size() == 0)
      throw std::invalid_argument(config_.algorithm + " needs a non-empty demonstration set");
    if (demos_->obsDim() != od || demos_->actDim() != ad)
      throw std::invalid_argument("demonstrations have obs/act dimensions " + std::to_string(demos_->obsDim()) + "/" +
                                  std::to_string(demos_->actDim()) + ", the environment " + std::to_string(od) + "/" +
                                  std::to_string(ad));
  }
  if (recipe_.needs_expert && !expert)
    throw std::invalid_argument(config_.algorithm + " needs an expert policy to label the visited states");
  // The parts draw their initial weights from rng_ in this order: policy, critic, the recipe's
  // reward model (a discriminator; airl's g, then h), behaviour cloning's split, its updater
  // (mgail's forward model).
  policy_ = GaussianPolicy(od, ad, config_.policy_hidden, config_.activation, config_.init_log_std);
  policy_.init(rng_);
  value_ = Mlp(layerSizes(od, config_.value_hidden, 1), config_.activation);
  value_.initOrthogonal(rng_, std::sqrt(2.0), 1.0);
  TrainerParts parts{config_,   env,  recipe_.needs_demonstrations ? demos_ : nullptr, policy_, value_,
                     obs_norm_, rng_, recipe_.needs_expert ? expert : nullptr};
  reward_ = recipe_.reward(parts);
  parts.reward = reward_.get();
  adversarial_ = dynamic_cast<AdversarialReward*>(reward_.get());

  obs_norm_ = RunningNormalizer(od, config_.obs_clip);
  if (!config_.normalize_obs) obs_norm_.setFrozen(true);
  // With demonstrations, the observation statistics start from the expert's states, so the first
  // rollout, BC and the discriminator all see normalized inputs.
  if (recipe_.needs_demonstrations) obs_norm_.update(demos_->obs);
  // An algorithm that learns from the demonstrations alone, normalized with these statistics:
  // rollouts (for monitoring) must not move them, or the saved policy would see other inputs than
  // it learned on. (dagger's dataset grows with the rollouts' states: its statistics follow them.)
  if (recipe_.freezes_obs_norm) obs_norm_.setFrozen(true);
  return_norm_ = RunningNormalizer(1);
  running_return_ = Eigen::VectorXd::Zero(N);

  if (config_.bc.epochs > 0 && recipe_.needs_demonstrations)
    parts.bc = std::make_unique<BehaviorCloning>(config_.bc, obs_norm_.normalize(demos_->obs), demos_->actions,
                                                 policy_.net().numParams(), rng_);
  updater_ = recipe_.updater(parts);
  actions_ = recipe_.actions ? recipe_.actions(parts) : std::make_unique<PolicyActions>(policy_);

  buffer_ = RolloutBuffer(N, config_.num_steps, od, ad);
  const int64_t per_iteration = int64_t(N) * config_.num_steps;
  num_iterations_ = std::max<int64_t>(1, (config_.total_env_steps + per_iteration - 1) / per_iteration);
  episode_return_ = Eigen::VectorXd::Zero(N);
  env_.reset(obs_);
}

void Trainer::rollout(IterationStats& stats) {
  const int N = buffer_.num_envs, T = buffer_.num_steps;
  const Eigen::VectorXd low = env_.actionLow(), high = env_.actionHigh();
  Eigen::MatrixXd group_obs, norm_obs, actions, env_actions, cut_obs;
  std::vector<int> cut_columns;

  // The envs are stepped in groups, in turn: a simulator node steps one group while the next
  // group's actions are computed here. Sampling goes group by group in env order, so the random
  // stream is the same for any group count (the products' last bits are not: env_groups).
  const int G = std::min(config_.env_groups, N);
  auto groupFirst = [&](int g) { return int(int64_t(N) * g / G); };
  auto act = [&](int t, int first, int n) {
    const Eigen::Index c0 = buffer_.index(t, first);
    group_obs = obs_.middleCols(first, n);
    buffer_.raw_obs.middleCols(c0, n) = group_obs;
    obs_norm_.normalize(group_obs, norm_obs);
    actions_->act(group_obs, norm_obs, rng_, buffer_, c0, actions);
    buffer_.obs.middleCols(c0, n) = norm_obs;
    buffer_.values.segment(c0, n) = value_.forward(norm_obs).row(0).transpose();
    env_actions = actions.cwiseMax(low.replicate(1, n)).cwiseMin(high.replicate(1, n));
    buffer_.env_actions.middleCols(c0, n) = env_actions;
    env_.startStep(first, env_actions);
  };
  auto record = [&](int t, int first, int n) {
    env_.finishStep(first, step_);
    const Eigen::Index c0 = buffer_.index(t, first);
    cut_columns.clear();
    for (int j = 0; j < n; ++j) {
      const int e = first + j;
      const Eigen::Index i = c0 + j;
      buffer_.true_rewards[i] = step_.reward[j];
      buffer_.terminated[i] = step_.terminated[j];
      buffer_.truncated[i] = step_.truncated[j] && !step_.terminated[j];
      buffer_.bootstrap_values[i] = 0.0;
      buffer_.raw_next_obs.col(i) =
          step_.terminated[j] || step_.truncated[j] ? step_.final_obs.col(j) : step_.obs.col(j);
      episode_return_[e] += step_.reward[j];
      if (step_.terminated[j] || step_.truncated[j]) {
        finished_returns_.push_back(episode_return_[e]);
        episode_return_[e] = 0.0;
        ++stats.episodes;
        if (buffer_.truncated[i]) cut_columns.push_back(j);
      } else if (t + 1 == T) {
        cut_columns.push_back(j);  // the rollout's end cuts the episode: bootstrap from the next obs
      }
    }
    // Bootstrap values of truncated episodes (true final obs) and of the last step (next obs).
    if (!cut_columns.empty()) {
      cut_obs.resize(obs_.rows(), Eigen::Index(cut_columns.size()));
      for (size_t k = 0; k < cut_columns.size(); ++k) {
        const int j = cut_columns[k];
        cut_obs.col(Eigen::Index(k)) =
            (step_.terminated[j] || step_.truncated[j]) ? step_.final_obs.col(j) : step_.obs.col(j);
      }
      const Eigen::MatrixXd v = value_.forward(obs_norm_.normalize(cut_obs));
      for (size_t k = 0; k < cut_columns.size(); ++k)
        buffer_.bootstrap_values[c0 + cut_columns[k]] = v(0, Eigen::Index(k));
    }
    obs_.middleCols(first, n) = step_.obs;
    stats.diverged_envs += int(step_.diverged.size());
  };

  for (int g = 0; g < G; ++g) act(0, groupFirst(g), groupFirst(g + 1) - groupFirst(g));
  for (int t = 0; t < T; ++t)
    for (int g = 0; g < G; ++g) {
      const int first = groupFirst(g), n = groupFirst(g + 1) - first;
      record(t, first, n);
      if (t + 1 < T) act(t + 1, first, n);
    }
  env_steps_ += buffer_.size();
}

IterationStats Trainer::iterate() {
  const auto start = std::chrono::steady_clock::now();
  IterationStats stats;
  stats.iteration = ++iteration_;
  stats.learning_rate = updater_->schedule(double(iteration_ - 1) / double(num_iterations_));
  updater_->beforeRollout(iteration_, policy_, rng_, stats);
  actions_->beginRollout(iteration_, buffer_, stats);
  rollout(stats);
  reward_->label(buffer_, rng_, stats);
  if (recipe_.learns_from_rewards && config_.reward_normalization != RewardNormalization::None)
    scaleRewardsByReturnStd(buffer_, config_.gamma, config_.reward_clip, running_return_,
                            config_.reward_normalization == RewardNormalization::ReturnStd ? &return_norm_ : nullptr);
  fillRewardStats(buffer_.rewards, config_.reward_histogram_bins, stats);
  updater_->update(policy_, value_, buffer_, rng_, stats);
  obs_norm_.update(buffer_.raw_obs);
  if (!policy_.net().params().allFinite() || !value_.params().allFinite())
    throw TrainingDiverged("iteration " + std::to_string(iteration_) + " made the " +
                           (policy_.net().params().allFinite() ? "critic's" : "policy's") +
                           " weights non-finite (a learning rate too high?); training stops");

  stats.env_steps = env_steps_;
  stats.true_return = windowMean(finished_returns_, config_.return_window);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.env_steps_per_sec = double(buffer_.size()) / std::max(secs, 1e-9);
  return stats;
}

namespace {
Eigen::VectorXd toVector(const Eigen::MatrixXd& m) { return Eigen::Map<const Eigen::VectorXd>(m.data(), m.size()); }
Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}
}  // namespace

void Trainer::save(Checkpoint& ck) const {
  putLoopFrame(ck, config_.algorithm, env_, {iteration_, env_steps_, rng_.state()});
  writePolicy(ck, policy_, obs_norm_);
  ck.put("value", value_.params());
  putNormalizer(ck, "return_norm", return_norm_);
  ck.put("running_return", running_return_);
  reward_->save(ck);
  updater_->save(ck);
  ck.put("obs", toVector(obs_));
  ck.put("episode_return", episode_return_);
  ck.put("finished_returns", toVector(finished_returns_));
  ck.putBytes("env_state", env_.saveState());
}

void Trainer::warmStart(const GaussianPolicy& policy, const RunningNormalizer& obs_norm) {
  const auto sizesText = [](const Mlp& net) {
    std::string text;
    for (int s : net.sizes()) text += (text.empty() ? "" : ",") + std::to_string(s);
    return text + " " + activationName(net.activation());
  };
  if (policy.net().sizes() != policy_.net().sizes() || policy.net().activation() != policy_.net().activation())
    throw std::invalid_argument("the initial policy has layers " + sizesText(policy.net()) + ", this run " +
                                sizesText(policy_.net()));
  if (obs_norm.dim() != obs_norm_.dim())
    throw std::invalid_argument("the initial policy's observation statistics have " + std::to_string(obs_norm.dim()) +
                                " dimensions, this run " + std::to_string(obs_norm_.dim()));
  policy_.net().params() = policy.net().params();
  obs_norm_.setState(obs_norm.count(), obs_norm.mean(), obs_norm.m2());
}

void Trainer::load(const Checkpoint& ck) {
  const LoopFrame frame = readLoopFrame(ck, config_.algorithm, env_);
  iteration_ = frame.iteration;
  env_steps_ = frame.env_steps;
  rng_.setState(frame.rng);
  policy_.net().params() = ck.get("policy", policy_.net().numParams());
  value_.params() = ck.get("value", value_.numParams());
  getNormalizer(ck, "obs_norm", obs_norm_);
  getNormalizer(ck, "return_norm", return_norm_);
  reward_->load(ck);
  updater_->load(ck);
  const Eigen::VectorXd fr = ck.get("finished_returns", -1);
  finished_returns_.assign(fr.data(), fr.data() + fr.size());
  // An environment that cannot save its state (simulator nodes) keeps the episodes it was reset
  // to at construction: the run continues from fresh episodes instead of the saved ones.
  // The running discounted return (return_std) belongs to those episodes: it restarts with them.
  const std::string env_state = ck.getBytes("env_state");
  if (env_state.empty()) {
    running_return_.setZero();
    episode_return_.setZero();
    return;
  }
  running_return_ = ck.get("running_return", env_.numEnvs());
  const Eigen::VectorXd obs = ck.get("obs", obs_.size());
  obs_ = Eigen::Map<const Eigen::MatrixXd>(obs.data(), obs_.rows(), obs_.cols());
  episode_return_ = ck.get("episode_return", env_.numEnvs());
  try {
    env_.loadState(env_state);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(ck.label("env_state") + ": " + e.what());
  }
}

std::string demonstrationSizeWarning(const TrainerConfig& config, Eigen::Index pairs) {
  const AlgorithmRecipe& recipe = findAlgorithm(config.algorithm);
  const bool clones = !recipe.learns_from_rewards && !recipe.adversarial;  // bc, dagger
  const std::string what = "the demonstrations hold only " + std::to_string(pairs) + " pairs: ";
  if (recipe.adversarial && pairs < 2 * Eigen::Index(config.disc_minibatches))
    return what + "fewer than 2 per discriminator minibatch (disc_minibatches " +
           std::to_string(config.disc_minibatches) + "); the expert the policy imitates is that small";
  if ((clones || config.bc.epochs > 0) && pairs < config.bc.batch_size)
    return what + "fewer than one behaviour-cloning batch (bc.batch_size " + std::to_string(config.bc.batch_size) +
           "); the expert the policy imitates is that small";
  return "";
}

namespace {
// Runs the envs with act(obs) -> actions (act_dim x N) until the first `episodes` episodes started
// have finished and returns their true returns in the order they started. A fixed set, whatever
// order the episodes end in: keeping the first ones to finish would drop the long (good) ones.
std::vector<double> runEpisodes(VecEnv& env, int episodes,
                                const std::function<void(const Eigen::MatrixXd&, Eigen::MatrixXd&)>& act) {
  const int N = env.numEnvs();
  std::vector<double> returns(size_t(std::max(episodes, 0)), 0.0);
  std::vector<int> episode_of(static_cast<size_t>(N));  // the start index of each env's running episode
  std::iota(episode_of.begin(), episode_of.end(), 0);
  int started = N, finished = 0;
  Eigen::VectorXd running = Eigen::VectorXd::Zero(N);
  Eigen::MatrixXd obs, actions;
  StepResult step;
  env.reset(obs);
  while (finished < episodes) {
    act(obs, actions);
    env.step(actions, step);
    for (int e = 0; e < N; ++e) {
      running[e] += step.reward[e];
      if (step.terminated[size_t(e)] || step.truncated[size_t(e)]) {
        const int k = episode_of[size_t(e)];
        if (k < episodes) {
          returns[size_t(k)] = running[e];
          ++finished;
        }
        episode_of[size_t(e)] = started++;
        running[e] = 0;
      }
    }
    obs = step.obs;
  }
  return returns;
}
}  // namespace

std::vector<double> evaluatePolicy(GaussianPolicy& policy, const RunningNormalizer& obs_norm, VecEnv& env, int episodes,
                                   bool deterministic, Rng& rng) {
  const int N = env.numEnvs();
  const Eigen::MatrixXd low = env.actionLow().replicate(1, N), high = env.actionHigh().replicate(1, N);
  Eigen::MatrixXd norm_obs;
  Eigen::VectorXd log_probs;
  return runEpisodes(env, episodes, [&](const Eigen::MatrixXd& obs, Eigen::MatrixXd& actions) {
    obs_norm.normalize(obs, norm_obs);
    if (deterministic)
      actions = policy.mean(norm_obs);
    else
      policy.sample(norm_obs, rng, actions, log_probs);
    actions = actions.cwiseMax(low).cwiseMin(high);
  });
}

// Uniform random actions within the bounds (+-1 where unbounded): the random-policy baseline.
std::vector<double> evaluateRandom(VecEnv& env, int episodes, Rng& rng) {
  Eigen::VectorXd low = env.actionLow(), high = env.actionHigh();
  for (Eigen::Index i = 0; i < low.size(); ++i) {
    if (!std::isfinite(low[i])) low[i] = -1;
    if (!std::isfinite(high[i])) high[i] = 1;
  }
  return runEpisodes(env, episodes, [&](const Eigen::MatrixXd&, Eigen::MatrixXd& actions) {
    actions.resize(low.size(), env.numEnvs());
    for (Eigen::Index e = 0; e < actions.cols(); ++e)
      for (Eigen::Index i = 0; i < actions.rows(); ++i) actions(i, e) = rng.uniform(low[i], high[i]);
  });
}

}  // namespace gail_vr
