#!/usr/bin/env bash
# Simulator throughput beside MuJoCo's own mujoco-testspeed (raw mj_step/s, divided by the
# task's frame skip for env steps). Expects the catkin build (scripts/setup.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${BENCH_VEC_ENV:-$root/build/.ws/devel/lib/gail_vr/bench_vec_env}
"$bin" "$root/models" "${1:-1.0}"
echo
echo "mujoco-testspeed (20000 steps, 1 thread, its default control noise):"
for pair in hopper:4 half_cheetah:5 walker2d:4; do
  task=${pair%%:*}; skip=${pair##*:}
  rate=$(mujoco-testspeed "$root/models/$task.xml" 20000 1 | awk '/Steps per second/ {print $5}')
  printf '%-13s %8s mj_step/s = %6d env-steps/s (frame skip %d)\n' "$task" "$rate" $((rate / skip)) "$skip"
done
