# WGAIL: a Wasserstein critic with gradient penalty; reward = critic output minus the rollout's lowest
# (docs/ARCHITECTURE.md §4.2).
# vr_lambda > 0 (with vr_scale, as in gail_vr.yaml) adds GAIL-VR's variance regularizer to this
# discriminator (on the critic's output); 0 (the default) leaves it as published.
algorithm: wgail
disc_epochs: 1
disc_minibatches: 4
reward_normalization: return_std   # the critic's scale drifts; keep PPO's rewards O(1). batch_return_std
# (each rollout's own return std) helps swimmer and is level over the seven tasks (docs/RESULTS.md,
# wgail_reward_norm): not shipped.
discriminator:
  hidden: [100, 100]
  learning_rate: 1.0e-4
  gp_coef: 10.0
