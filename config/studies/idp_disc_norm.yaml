# Issue 10's inverted_double_pendulum collapse: the main table's runs end with the discriminator
# near chance (D-loss 1.1-1.3) and the policy's pairs mostly taken for the expert's, the mark of
# inputs that move under it (study disc_norm found this on inverted_pendulum). The main table's
# runs of every adversarial algorithm with the discriminator's inputs normalized by the
# demonstrations' own statistics, fixed for the run.
#   rosrun gail_vr study config/studies/idp_disc_norm.yaml --jobs 2
tasks: [inverted_double_pendulum]
algorithms: [gail, gail_gp, wgail, gail_vr]
seeds: [1, 2, 3]
demos: 4
variants:
  expert: {params: {disc_obs_normalizer: expert}}
