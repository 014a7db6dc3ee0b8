# Issue 10's diagnosis of the observation normalizer (docs/RESULTS.md): the discriminator's inputs
# normalized with the shared running statistics (shipped) or with the demonstrations' own, fixed.
# reacher's shared runs are study small's default variant (the same runs bit for bit).
#   rosrun gail_vr study config/studies/disc_norm.yaml --jobs 2
tasks: [inverted_pendulum, reacher]
algorithms: [gail, gail_vr]
seeds: [1, 2, 3]
demos: 4
variants:
  shared: {tasks: [inverted_pendulum]}
  expert: {params: {disc_obs_normalizer: expert}}
