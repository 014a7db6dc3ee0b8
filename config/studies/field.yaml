# Issue 13: the rest of the field (AIRL, DAgger, MGAIL) on inverted_pendulum and hopper, with the main
# table's settings (4 demonstration episodes, every 20th pair, the task's budget, seeds 1-3), and
# airl with GAIL-VR's regularizer (vr_lambda 0.1, per_step) beside it. dagger's expert is the
# shipped one (data/experts/<task>.ck).
#   rosrun gail_vr study config/studies/field.yaml --jobs 1
tasks: [inverted_pendulum, hopper]
algorithms: [airl, dagger, mgail]
seeds: [1, 2, 3]
demos: 4
params: {airl: {reward_floor: false}}   # AIRL as published; the floor variant is the shipped airl.yaml
variants:
  main: {}
  vr0.1: {params: {vr_lambda: 0.1, vr_scale: per_step}, algorithms: [airl]}
  state_only: {params: {airl: {state_only: true, reward_floor: false}}, algorithms: [airl]}
  # The failure's cause tested: AIRL's reward turns negative once the discriminator catches up, and
  # on these terminating tasks the policy then ends its episodes; with the floor it cannot.
  floor: {params: {airl: {reward_floor: true}}, algorithms: [airl]}
  # airl with the floor, with and without the regularizer (against floor above).
  floor_vr0.1: {params: {airl: {reward_floor: true}, vr_lambda: 0.1, vr_scale: per_step}, algorithms: [airl]}
