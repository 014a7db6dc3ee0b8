#!/usr/bin/env bash
# Re-makes the shipped experts data/experts/<task>.ck (policy + observation normalizer) and
# prints their evaluation (10 episodes, mean actions, reset seed 1000, never used in training:
# training resets use the training seed). The figures are in docs/EXPERTS.md. About 90 minutes
# on 2 cores for all eight; pass task names to make fewer.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/build/.ws/devel/lib/gail_vr"
[ -x "$bin/train_expert" ] || "$root/scripts/setup.sh"
# Common settings (train_expert's defaults): 4 envs x 512 steps per iteration, 10 epochs of 32
# minibatches, Adam 3e-4 annealed to 0, clip 0.2, 64x64 tanh, return-std reward scaling.
# "fine" (half_cheetah): 1 env x 512 steps, 20 epochs of 8 minibatches, clip 0.1, 256x256 ReLU
# and a small initial noise (log std -2), after the SB3 zoo's tuned settings for that task.
fine="--num-envs 1 --batch 512 --minibatches 8 --epochs 20 --clip 0.1 --init-log-std -2 --hidden 256,256 --activation relu"
# Seeds: the first of those tried (1, 2, ...) that balanced or walked every validation episode
# (reset seed 2000; docs/EXPERTS.md).
settings_of() {
  case $1 in
    half_cheetah) echo "--seed 1 --steps 1000000 $fine --lr 2e-5 --gamma 0.98 --gae-lambda 0.92 --entropy-coef 0.0004" ;;
    walker2d) echo "--seed 4 --steps 2000000" ;;
    ant) echo "--seed 1 --steps 3000000" ;;
    swimmer) echo "--seed 1 --steps 1000000 --gamma 0.9999" ;;  # a long horizon (as the tuned SB3 zoo setting)
    *) echo "--seed 1 --steps 1000000" ;;
  esac
}
for task in ${@:-half_cheetah hopper walker2d ant swimmer reacher inverted_pendulum inverted_double_pendulum}; do
  if [ "$task" = inverted_double_pendulum ]; then
    # No PPO policy we trained balanced every start; the model's own regulator does (EXPERTS.md).
    "$bin/lqr_expert" --task "$task" --output "$root/data/experts/$task.ck"
  else
    # shellcheck disable=SC2046
    "$bin/train_expert" --task "$task" --threads 1 $(settings_of "$task") --output "$root/data/experts/$task.ck" | tail -n 2
  fi
  "$bin/evaluate_policy" --policy "$root/data/experts/$task.ck" --episodes 10 --seed 1000 | tail -n 1
done
