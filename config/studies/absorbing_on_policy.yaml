# The DAC issue's small study, its on-policy half: gail_gp with absorbing states on hopper, walker2d
# and ant, against the first study's gail_gp rows without them (docs/results/paper_main, merged).
# The first study's protocol exactly (4 demonstration episodes, every 20th pair, 8 envs, each
# task's own budget: 1M hopper, 3M walker2d and ant), seeds 1-3; only `absorbing` differs.
#   rosrun gail_vr study $(rospack find gail_vr)/config/studies/absorbing_on_policy.yaml --only '*/absorbing/*/*' --jobs 2
# Variant `main` is the first study's runs themselves, not run again: the aggregate merges them
# with --merge docs/results/paper_main/runs.csv.
# Machine time: 11 minutes an ant or walker2d run, 77 seconds a hopper run (one thread).
tasks: [hopper, walker2d, ant]
algorithms: [gail_gp]
seeds: [1, 2, 3]
demos: 4
variants:
  main: {}
  absorbing: {params: {absorbing: true}}
