# Issue 10's reacher failure: are 11 expert pairs (4 episodes of 50 steps, every 20th) too few for
# any discriminator? The same runs as the main table's reacher rows with every pair kept (200).
#   rosrun gail_vr study config/studies/reacher_pairs.yaml --jobs 1
tasks: [reacher]
algorithms: [gail, gail_vr, gail_gp]
seeds: [1, 2, 3]
demos: 4
subsample: 1
variants:
  every_pair: {}
