# AIRL (Fu et al. 2018): D = exp(f) / (exp(f) + pi(a|s)) with f = g(s, a) + gamma h(s') - h(s),
# reward log D - log(1 - D) = f - log pi (core/airl.h). The discriminator settings below are g's
# and h's (two MLPs of these hidden sizes, each with its own Adam of this learning rate).
# airl/state_only: true learns g(s) instead, the reward that transfers to changed dynamics; the
# learned g is in the checkpoint, and ppo with reward_checkpoint: <that checkpoint> trains on it.
# vr_lambda > 0 (with vr_scale, as in gail_vr.yaml) adds GAIL-VR's variance regularizer on the
# reward f - log pi; 0 (the default) leaves AIRL as published.
algorithm: airl
airl:
  state_only: false
  # The rollout's lowest reward is its zero. AIRL's f - log pi turns negative once the
  # discriminator catches up, and on a task that terminates the policy then learns to end its
  # episodes (docs/RESULTS.md, study field: hopper -0.004 as published, ~0.9 with the floor).
  # false is AIRL as published.
  reward_floor: true
  # true: the policy's reward is D's logit f - log pi, as published, which pays for the policy's
  # entropy at weight 1 in f's units (its noise runs away on most tasks); false: f alone, as the
  # imitation library trains AIRL's generator, which stops the runaway and lets the discriminator
  # saturate instead (docs/RESULTS.md, study airl_entropy): not shipped.
  entropy_bonus: true
disc_epochs: 1
disc_minibatches: 4
reward_normalization: return_std   # f - log pi has no fixed scale or sign; keep PPO's rewards O(1)
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
