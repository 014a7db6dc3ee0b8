# The second study's few-data rows (docs/RESULTS.md, "The second study"): 1 and 10 demonstration
# episodes on hopper, walker2d and ant, seeds 1-3, dac (1M env steps, one env) against on-policy
# gail_gp (8 envs, each task's budget); dac + GAIL-VR joins at the λ the sweep (dac_lambda.yaml)
# supports. The 4-episode points are the main table's runs (offpolicy.yaml: its dac runs and the
# first study's gail_gp), taken from its runs.csv and not run again:
#   rosrun gail_vr study config/studies/dac_few.yaml --merge docs/results/offpolicy/runs.csv --jobs 2
#   rosrun gail_vr study config/studies/dac_few.yaml --aggregate --merge docs/results/offpolicy/runs.csv \
#     --out docs/results/dac_few --images docs/images/study_dac_few
# Machine time: dac's 18 runs, 18M env steps at ~7.2 ms a step beside another run, about 36 hours
# of one core; gail_gp's 18 about 1.8 (77, 330 and 650 s a run on hopper, walker2d and ant,
# absorbing_on_policy).
tasks: [hopper, walker2d, ant]
algorithms: [dac]
seeds: [1, 2, 3]
num_envs: 1
steps: 1000000
variants:
  dac: {}
  demos_1: {demos: 1}
  demos_10: {demos: 10}
  main: {algorithms: [gail_gp], num_envs: 8, steps: null}
  demos_1_on_policy: {demos: 1, algorithms: [gail_gp], num_envs: 8, steps: null}
  demos_10_on_policy: {demos: 10, algorithms: [gail_gp], num_envs: 8, steps: null}
compare: [[demos_1/dac, demos_1_on_policy/gail_gp], [demos_10/dac, demos_10_on_policy/gail_gp]]
