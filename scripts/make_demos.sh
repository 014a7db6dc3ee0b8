#!/usr/bin/env bash
# Re-makes the shipped demonstration bags data/demos/<task>.bag from the shipped experts: 10 whole
# episodes each (so that 1, 4 or 10 can be chosen), mean actions, reset seed 1000, native format,
# every pair kept, bz2.
#   scripts/make_demos.sh [task ...]             the shipped bags (default: all eight tasks)
#   scripts/make_demos.sh --sampled [task ...]   the experts' sampled actions instead (what the
#                                                learner's discriminator sees of its own policy), to
#                                                build/demos_sampled/<task>.bag (study sampled_demos)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/build/.ws/devel/lib/gail_vr"
[ -x "$bin/record_demonstrations" ] || "$root/scripts/setup.sh"
out=data/demos stochastic=0
if [ "${1:-}" = --sampled ]; then
  out=build/demos_sampled stochastic=1
  shift
fi
cd "$root"  # the bags name their policy by this relative path
mkdir -p "$out"
for task in ${@:-half_cheetah hopper walker2d ant swimmer reacher inverted_pendulum inverted_double_pendulum}; do
  "$bin/record_demonstrations" --policy "data/experts/$task.ck" --episodes 10 --seed 1000 --stochastic "$stochastic" \
    --compression bz2 --output "$out/$task.bag" | tail -n 1
done
