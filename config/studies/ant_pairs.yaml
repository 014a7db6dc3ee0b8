# Issue 10's ant failure: are 200 expert pairs (4 episodes of 1000 steps, every 20th) too few for a
# discriminator on 27 observation dimensions? The main table's ant seed 1 of gail and gail_gp with
# every pair kept (4000).
#   rosrun gail_vr study config/studies/ant_pairs.yaml --jobs 2
tasks: [ant]
algorithms: [gail, gail_gp]
seeds: [1]
demos: 4
subsample: 1
variants:
  every_pair: {}
