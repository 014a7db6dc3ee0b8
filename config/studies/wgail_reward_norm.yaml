# Issue 10: WGAIL fails on swimmer in the main table (0.233): its critic tells the expert apart
# by a wide margin (Wasserstein estimate -1.8 to -8.2) while the rollout's reward std is <= 0.003
# per step. `expert` normalizes the discriminator's inputs by the demonstrations' own statistics,
# fixed for the run (is the running normalizer the cause?); `no_reward_norm` turns off wgail's
# division of the rewards by the running return std, on swimmer and on hopper (where wgail works);
# `batch_return_std` divides by the return std of each rollout alone, without the run's history,
# on the main table's seven tasks (ant aside) and seeds.
#   rosrun gail_vr study config/studies/wgail_reward_norm.yaml --jobs 2
tasks: [swimmer, hopper]
algorithms: [wgail]
seeds: {hopper: [1, 2, 3, 4], default: [1, 2, 3]}
demos: 4
variants:
  expert: {params: {disc_obs_normalizer: expert}, tasks: [swimmer]}
  no_reward_norm: {params: {reward_normalization: none}}
  batch_return_std:
    params: {reward_normalization: batch_return_std}
    tasks: [hopper, half_cheetah, walker2d, swimmer, reacher, inverted_pendulum, inverted_double_pendulum]
    seeds: {hopper: [1, 2, 3, 4, 5], half_cheetah: [1, 2, 3, 4, 5], walker2d: [1, 2, 3, 4, 5], default: [1, 2, 3]}
