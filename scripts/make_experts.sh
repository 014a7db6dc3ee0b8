#!/usr/bin/env bash
# Re-makes the shipped PPO experts data/experts/<task>.ck (policy + observation normalizer) and
# prints their evaluation (10 episodes, mean actions, seed 1000). The figures are in
# docs/EXPERTS.md. About 45 minutes on 2 cores for all eight; pass task names to make fewer.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/build/.ws/devel/lib/gail_vr"
[ -x "$bin/train_expert" ] || "$root/scripts/setup.sh"
steps_of() {
  case $1 in
    walker2d) echo 2000000 ;;
    ant) echo 3000000 ;;
    *) echo 1000000 ;;
  esac
}
for task in ${@:-half_cheetah hopper walker2d ant swimmer reacher inverted_pendulum inverted_double_pendulum}; do
  gamma=0.99
  [ "$task" = swimmer ] && gamma=0.9999  # swimmer's reward needs a long horizon (as the tuned SB3 zoo setting)
  "$bin/train_expert" --task "$task" --steps "$(steps_of "$task")" --seed 1 --num-envs 4 --threads 1 \
    --gamma "$gamma" --output "$root/data/experts/$task.ck" | tail -n 2
  "$bin/evaluate_policy" --policy "$root/data/experts/$task.ck" --episodes 10 --seed 1000 | tail -n 1
done
