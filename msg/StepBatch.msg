# The reply to one ActionBatch (or to a reset): the state of the environments it stepped
# ([first_env, first_env + num_envs); a reset reply has every env) after the step.
std_msgs/Header header
uint64 session             # the ActionBatch's session; a reset reply's is new (a random nonce per ~reset)
uint64 seq                 # the ActionBatch's sequence number
bool error                 # the ActionBatch was rejected; see error_message, nothing was stepped
string error_message
uint32 first_env
uint32 num_envs
uint32 obs_dim
float64[] obs              # num_envs x obs_dim, after auto-reset
float64[] reward           # num_envs, true reward of the step
bool[] terminated          # num_envs
bool[] truncated           # num_envs
float64[] final_obs        # num_envs x obs_dim, the true last observation of an ended episode
uint32[] diverged          # indices (0 = first_env) of envs reset because the simulation diverged
