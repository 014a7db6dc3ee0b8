# Issue 10: AIRL's reward f - log pi pays for entropy, and in the main table its policy's noise
# grows without bound on swimmer and reacher (entropy 13-17 on 2-D actions, log-std 5-7, the
# reward's spread ~0.001-0.03), where it scores 0.18 and -1.6. Does a ceiling on PPO's log-std
# (ppo.max_log_std) at its initial value 0 let the imitation signal through?
#   rosrun gail_vr study config/studies/airl_log_std.yaml --jobs 2
tasks: [reacher, swimmer, hopper]
algorithms: [airl]
seeds: [1, 2, 3]
demos: 4
variants:
  ceiling0: {params: {ppo: {max_log_std: 0.0}}}
