# The first dac runs (the DAC issue, before its small study): does dac imitate hopper and
# walker2d from 4 demonstration episodes (every 20th pair) in a few hundred thousand env steps, what
# do absorbing states do on hopper, and what does GAIL-VR's term on the critics (vr_lambda 0.1, in
# per-step units as on policy) do there? One seed, one env per run (one update per env step); the
# env steps are what the session's machine time allowed.
#   rosrun gail_vr study $(rospack find gail_vr)/config/studies/dac_first.yaml --jobs 2
tasks: [hopper, walker2d]
algorithms: [dac]
seeds: [1]
demos: 4
num_envs: 1
steps: 300000
variants:
  absorbing: {tasks: [hopper]}
  no_absorbing: {tasks: [hopper], steps: 100000, params: {absorbing: false}}
  absorbing_180k: {tasks: [walker2d], steps: 180000}
  absorbing_150k: {tasks: [hopper], steps: 150000}
  vr_100k: {tasks: [hopper], steps: 100000, params: {vr_lambda: 0.1}}
