# A validated demonstration dataset, as served by demo_node (latched) and ~get_demonstrations.
std_msgs/Header header
string task
uint32 obs_dim
uint32 act_dim
float64[] observations       # num_pairs x obs_dim, row-major (pair 0 first)
float64[] actions            # num_pairs x act_dim, row-major
float64[] next_observations  # num_pairs x obs_dim: the observation after each pair (AIRL's s'), or empty
uint8[] has_next             # num_pairs flags: 1 where next_observations holds it (not after an episode's last pair)
uint32[] trajectory_starts   # index of each trajectory's first pair
uint32[] trajectory_lengths
float64[] trajectory_returns # whole-episode true returns (NaN when the source has no reward)
uint8[] trajectory_ends      # per trajectory: 0 unknown (joint_state bags), 1 terminated, 2 truncated by the time limit
uint32 subsample             # each pair stands for this many recorded steps (every subsample-th pair was kept)
string source                # the bag files (or "live") it came from
