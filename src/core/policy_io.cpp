#include "gail_vr/core/policy_io.h"

namespace gail_vr {

void putNormalizer(Checkpoint& ck, const std::string& name, const RunningNormalizer& n) {
  ck.putDouble(name + ".count", n.count());
  ck.put(name + ".mean", n.mean());
  ck.put(name + ".m2", n.m2());
  ck.putDouble(name + ".clip", n.clip());
}

void getNormalizer(const Checkpoint& ck, const std::string& name, RunningNormalizer& n) {
  n.setState(ck.getDouble(name + ".count"), ck.get(name + ".mean", n.dim()), ck.get(name + ".m2", n.dim()));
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
  opt.setSteps(ck.getInt(name + ".steps"));
  opt.setLearningRate(ck.getDouble(name + ".lr"));
}

void writePolicy(Checkpoint& ck, const GaussianPolicy& policy, const RunningNormalizer& obs_norm) {
  const std::vector<int>& sizes = policy.net().sizes();
  Eigen::VectorXd s(Eigen::Index(sizes.size()));
  for (size_t i = 0; i < sizes.size(); ++i) s[Eigen::Index(i)] = sizes[i];
  ck.put("policy.sizes", s);
  ck.putBytes("policy.activation", activationName(policy.net().activation()));
  ck.put("policy", policy.net().params());
  putNormalizer(ck, "obs_norm", obs_norm);
}

PolicySnapshot readPolicy(const Checkpoint& ck) {
  const Eigen::VectorXd s = ck.get("policy.sizes", -1);
  if (s.size() < 2) throw CheckpointError("policy.sizes must list at least input and output sizes");
  std::vector<int> hidden;
  for (Eigen::Index i = 1; i + 1 < s.size(); ++i) hidden.push_back(int(s[i]));
  const int obs_dim = int(s[0]), act_dim = int(s[s.size() - 1]);
  PolicySnapshot snap;
  try {
    snap.policy = GaussianPolicy(obs_dim, act_dim, hidden, parseActivation(ck.getBytes("policy.activation")));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(std::string("bad policy description: ") + e.what());
  }
  snap.policy.net().params() = ck.get("policy", snap.policy.net().numParams());
  snap.obs_norm = RunningNormalizer(obs_dim, ck.getDouble("obs_norm.clip"));
  getNormalizer(ck, "obs_norm", snap.obs_norm);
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
