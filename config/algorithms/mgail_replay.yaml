# MGAIL (Baram et al. 2017) in the replay loop: every env step's transition joins a
# replay buffer, and each update takes one step of the forward model s' = s + m([s; a]) and one
# of gail's BCE discriminator on a replay batch, and one step of the policy: its score log D at
# `mgail/chunks` runs of `mgail/horizon` real replayed states, carried back through the model
# (core/mgail.h). The policy's learning rate is policy/learning_rate (the task's), constant;
# ppo/max_grad_norm clips its gradient; mgail/min_log_std floors its log-std (none by default, and
# not the task files' ppo/min_log_std, which is PPO's). mgail/critic (off) adds critics at the
# chains' ends, beyond the paper. Not the paper's either: the discriminator's gradient penalty
# (gp_coef 10; 0 is the paper's). Without it the discriminator saturates (D-loss 0.007) and the
# policy keeps inverted_pendulum's pole up for 45-60 steps; with it seeds 1-3 reach 122-482 (of
# 1000) at 21k-43k env steps, then the gradient through 16 steps of the model grows past 1e3 (to
# 1e23-1e28 before clipping) and the pole falls in 3 steps. Neither learns the task (study
# mgail_replay, docs/RESULTS.md).
# No critic, so vr_lambda stays 0; no absorbing states (a chunk's chain cannot pass through a
# termination). mgail/model_epochs, model_minibatches, epochs and minibatches are the on-policy
# mgail's.
algorithm: mgail_replay
num_steps: 1000            # vector steps per iteration (a progress line, CSV row and stats message each)
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
  gp_coef: 10.0
mgail:
  model_hidden: [200, 200]
  model_learning_rate: 1.0e-3
  horizon: 16
  chunks: 16
replay:
  size: 1000000
  learning_starts: 10000
  batch_size: 256
  updates_per_step: 1
  save: true
