# Distribution of the training reward over one iteration's rollout (fake reward for the
# adversarial algorithms).
std_msgs/Header header
int64 iteration
float64 mean
float64 std
float64 median
float64 min
float64 max
float64[] histogram   # counts in equal bins over [min, max]
