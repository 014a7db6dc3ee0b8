# PPO on the environment's true reward (how the shipped experts are made).
algorithm: ppo
reward_normalization: return_std
