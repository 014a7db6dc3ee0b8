# One step of a demonstration (DESIGN 3): recorded on /expert/transition.
std_msgs/Header header   # stamp: simulated time of the observation
uint32 episode           # 0, 1, ... in recording order
uint32 step              # 0, 1, ... within the episode
float64[] observation    # obs_dim, the observation the action was chosen from
float64[] action         # act_dim, the action sent to the environment
float64 reward           # the environment's true reward for this step
bool terminated          # the episode ended here in a terminal state
bool truncated           # the episode ended here by its time limit
