#!/usr/bin/env bash
# Re-makes the shipped demonstration bags data/demos/<task>.bag from the shipped experts: whole
# episodes with mean actions, reset seed 1000, native format, bz2. 10 episodes for hopper (the
# main job) and reacher (50-step episodes), 5 for the other 1000-step tasks, so that all shipped
# data stay a few MB.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/build/.ws/devel/lib/gail_vr"
[ -x "$bin/record_demonstrations" ] || "$root/scripts/setup.sh"
cd "$root"  # the bags name their policy by this relative path
for task in ${@:-half_cheetah hopper walker2d ant swimmer reacher inverted_pendulum inverted_double_pendulum}; do
  episodes=5
  case $task in hopper|reacher) episodes=10 ;; esac
  "$bin/record_demonstrations" --policy "data/experts/$task.ck" --episodes "$episodes" --seed 1000 \
    --compression bz2 --output "data/demos/$task.bag" | tail -n 1
done
