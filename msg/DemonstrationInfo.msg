# Latched description of a demonstration bag (on /expert/info).
string task
uint32 obs_dim
uint32 act_dim
uint32 num_episodes
float64[] episode_returns
uint32[] episode_lengths
string policy            # what produced it: a checkpoint path, "scripted", "teleoperation", ...
bool deterministic       # mean actions (true) or sampled (false)
uint64 seed
