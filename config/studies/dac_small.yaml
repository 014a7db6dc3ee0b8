# The DAC issue's small study: dac with and without absorbing states on hopper, walker2d and ant,
# 4 demonstration episodes (every 20th pair), 3 seeds, one env per run (DAC's setting: one update
# per env step), 500k env steps on hopper and walker2d, 1M on ant.
#   rosrun gail_vr study $(rospack find gail_vr)/config/studies/dac_small.yaml --jobs 2
# Machine time, measured: hopper seed 1's 500k env steps took 3615 s with a second run beside it
# (7.2 ms a step: one update of SAC 256x256 and the discriminator's step). So about an hour a 500k
# run, two a 1M run: 24 hours in all, 12 on 2 cores.
# raw_obs: the discriminator on raw observations (DAC's), not the demonstrations' standardized
# units, where hopper's torso angle (expert std 0.04) weighs 25 times its raw size under the
# gradient penalty; hopper only at first, 3 hours more.
tasks: [hopper, walker2d]
algorithms: [dac]
seeds: [1, 2, 3]
demos: 4
num_envs: 1
steps: 500000
variants:
  absorbing: {}
  no_absorbing: {params: {absorbing: false}}
  absorbing_ant: {tasks: [ant], steps: 1000000}
  no_absorbing_ant: {tasks: [ant], steps: 1000000, params: {absorbing: false}}
  raw_obs: {tasks: [hopper], params: {disc_obs_normalizer: none}}
