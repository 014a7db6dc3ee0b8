#include "gail_vr/core/policy_io.h"

namespace gail_vr {

void putNormalizer(Checkpoint& ck, const std::string& name, const RunningNormalizer& n) {
  ck.putDouble(name + ".count", n.count());
  ck.put(name + ".mean", n.mean());
  ck.put(name + ".m2", n.m2());
  ck.putDouble(name + ".clip", n.clip());
}

void getNormalizer(const Checkpoint& ck, const std::string& name, RunningNormalizer& n) {
  const double count = ck.getDouble(name + ".count");
  const Eigen::VectorXd mean = ck.get(name + ".mean", n.dim()), m2 = ck.get(name + ".m2", n.dim());
  if (count < 0) throw CheckpointError(ck.label(name + ".count") + " is " + std::to_string(count) + ", expected >= 0");
  if ((m2.array() < 0).any()) throw CheckpointError(ck.label(name + ".m2") + " holds a negative sum of squares");
  n.setState(count, mean, m2);
}

RunningNormalizer readNormalizer(const Checkpoint& ck, const std::string& name, int dim) {
  const double clip = ck.getDouble(name + ".clip");
  if (!(clip > 0)) throw CheckpointError(ck.label(name + ".clip") + " is " + std::to_string(clip) + ", expected > 0");
  RunningNormalizer n(dim, clip);
  getNormalizer(ck, name, n);
  return n;
}

void putOptimizer(Checkpoint& ck, const std::string& name, const Optimizer& opt) {
  ck.put(name + ".m", opt.firstMoment());
  ck.put(name + ".v", opt.secondMoment());
  ck.putInt(name + ".steps", opt.steps());
  ck.putDouble(name + ".lr", opt.learningRate());
}

void getOptimizer(const Checkpoint& ck, const std::string& name, Optimizer& opt) {
  opt.firstMoment() = ck.get(name + ".m", opt.firstMoment().size());
  opt.secondMoment() = ck.get(name + ".v", opt.secondMoment().size());
  opt.setSteps(ck.getCount(name + ".steps"));
  opt.setLearningRate(ck.getDouble(name + ".lr"));
}

void writePolicy(Checkpoint& ck, const GaussianPolicy& policy, const RunningNormalizer& obs_norm) {
  const std::vector<int>& sizes = policy.net().sizes();
  Eigen::VectorXd s(Eigen::Index(sizes.size()));
  for (size_t i = 0; i < sizes.size(); ++i) s[Eigen::Index(i)] = sizes[i];
  ck.put("policy.sizes", s);
  ck.putBytes("policy.activation", activationName(policy.net().activation()));
  ck.put("policy", policy.net().params());
  if (policy.squashed()) {
    ck.put("policy.squash_low", policy.squashLow());
    ck.put("policy.squash_high", policy.squashHigh());
  }
  putNormalizer(ck, "obs_norm", obs_norm);
}

PolicySnapshot readPolicy(const Checkpoint& ck) {
  const std::vector<int> s = ck.getLayerSizes("policy.sizes", "policy", 1);  // one log-std per action
  const std::vector<int> hidden(s.begin() + 1, s.end() - 1);
  const int obs_dim = s.front(), act_dim = s.back();
  PolicySnapshot snap;
  try {
    snap.policy = GaussianPolicy(obs_dim, act_dim, hidden, parseActivation(ck.getBytes("policy.activation")));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(std::string("bad policy description: ") + e.what());
  }
  snap.policy.net().params() = ck.get("policy", snap.policy.net().numParams());
  if (ck.has("policy.squash_low")) {
    try {
      snap.policy.squashTo(ck.get("policy.squash_low", act_dim), ck.get("policy.squash_high", act_dim));
    } catch (const std::invalid_argument& e) {
      throw CheckpointError(ck.label("policy.squash_low") + ": " + e.what());
    }
  }
  snap.obs_norm = readNormalizer(ck, "obs_norm", obs_dim);
  snap.obs_norm.setFrozen(true);
  if (ck.has("task")) snap.task = ck.getBytes("task");
  return snap;
}

Eigen::MatrixXd PolicySnapshot::act(const Eigen::MatrixXd& raw_obs, const Eigen::VectorXd& low,
                                    const Eigen::VectorXd& high) {
  const Eigen::MatrixXd& mu = policy.mean(obs_norm.normalize(raw_obs));
  return mu.cwiseMax(low.replicate(1, mu.cols())).cwiseMin(high.replicate(1, mu.cols()));
}

}  // namespace gail_vr
