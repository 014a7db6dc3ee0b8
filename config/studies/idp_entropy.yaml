# Issue 10's inverted_double_pendulum collapse: every adversarial run passes 0.9 and then falls,
# with the policy's entropy down to about -2. Does an entropy bonus (PPO's entropy_coef, 0 in the
# shipped configs) keep the policy from collapsing? gail and gail_vr, the main table's settings.
#   rosrun gail_vr study config/studies/idp_entropy.yaml --jobs 1
tasks: [inverted_double_pendulum]
algorithms: [gail, gail_vr]
seeds: [1, 2, 3]
demos: 4
variants:
  entropy0.01: {params: {ppo: {entropy_coef: 0.01}}}
