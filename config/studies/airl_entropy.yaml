# Issue 10: AIRL's policy reward f - log pi pays for the policy's entropy at weight 1 in f's
# units, and in the main table its log-std grows without bound (end entropy 13-155) on
# half_cheetah, walker2d, swimmer and reacher, where it scores -1.6 to 0.18. A ceiling on the
# log-std only trades the runaway for a saturated discriminator (study airl_log_std). Does
# training the policy on f alone (airl.entropy_bonus: false, as the imitation library trains
# AIRL's generator) imitate? Every other setting is the main table's (shipped airl.yaml).
#   rosrun gail_vr study config/studies/airl_entropy.yaml --jobs 2
tasks: [reacher, hopper, swimmer, half_cheetah, walker2d]
algorithms: [airl]
seeds: [1, 2, 3]
demos: 4
variants:
  no_bonus: {params: {airl: {entropy_bonus: false}}}
