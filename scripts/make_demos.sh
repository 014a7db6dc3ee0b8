#!/usr/bin/env bash
# Re-makes the shipped demonstration bags data/demos/<task>.bag from the shipped experts: 10 whole
# episodes each (so that 1, 4 or 10 can be chosen), mean actions, reset seed 1000, native format,
# every pair kept, bz2.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/build/.ws/devel/lib/gail_vr"
[ -x "$bin/record_demonstrations" ] || "$root/scripts/setup.sh"
cd "$root"  # the bags name their policy by this relative path
for task in ${@:-half_cheetah hopper walker2d ant swimmer reacher inverted_pendulum inverted_double_pendulum}; do
  "$bin/record_demonstrations" --policy "data/experts/$task.ck" --episodes 10 --seed 1000 \
    --compression bz2 --output "data/demos/$task.bag" | tail -n 1
done
