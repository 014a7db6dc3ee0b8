# The DAC issue's MGAIL part: MGAIL as Baram et al. (2017) published it, in the replay loop
# (mgail_replay: forward model, discriminator and policy from the replay buffer), with a gradient
# penalty on the discriminator, which the paper's has not (config/algorithms/mgail_replay.yaml).
# Does it learn inverted_pendulum (target >= 0.9) and hopper (>= 0.8), where the on-policy mgail
# scored 0.02-0.10 and 0.00 (study `field`)? 4 demonstration episodes every 20th pair, one env,
# one update per env step, seeds 1-3 (hopper and the no-penalty diagnosis: seed 1).
#   rosrun gail_vr study $(rospack find gail_vr)/config/studies/mgail_replay.yaml --jobs 1
tasks: [inverted_pendulum]
algorithms: [mgail_replay]
seeds: [1, 2, 3]
demos: 4
num_envs: 1
steps: 100000
variants:
  default: {}
  hopper: {tasks: [hopper], steps: 300000, seeds: [1]}
  # The counterparts of the shipped choices: the paper's discriminator without the penalty (one
  # seed, a diagnosis), and a shorter chain through the model (the same 256 states an update).
  no_penalty: {params: {discriminator: {gp_coef: 0.0}}, seeds: [1]}
  horizon_8: {params: {mgail: {horizon: 8, chunks: 32}}}
  # An action clipped at the bounds passes no gradient (the clip's own derivative), instead of
  # passing it straight through to the policy.
  clip_derivative: {params: {mgail: {straight_through: false}}}
  # The chain explodes as the policy's noise collapses (entropy 1.4 -> -1.9 to -2.8): with a
  # log-std floor at -1 (sigma 0.37 of the +-3 range), does it still? One seed, a diagnosis.
  log_std_floor: {params: {mgail: {min_log_std: -1.0}}, seeds: [1]}
  # Beyond the paper: twin critics of -log(1 - D) value each chain's last step (mgail/critic),
  # with the shipped 16-step chain and with a 4-step one (the same 256 states an update), the
  # log-std floored at -2 as the policy-gradient learners' task files have it.
  critic: {params: {mgail: {critic: true, min_log_std: -2.0}}, seeds: [1]}
  critic_horizon_4: {params: {mgail: {critic: true, horizon: 4, chunks: 64, min_log_std: -2.0}}}
  hopper_critic_horizon_4:
    tasks: [hopper]
    steps: 300000
    seeds: [1]
    params: {mgail: {critic: true, horizon: 4, chunks: 64, min_log_std: -2.0}}
