#!/usr/bin/env bash
# ROS lock-step benchmark: env-steps/s of hopper through sim_node (another process, ActionBatch
# out, StepBatch back) vs. the in-process MujocoVecEnv on one thread, at 1, 16 and 64 envs.
# Builds nothing: bench_sim_node and sim_node come from scripts/setup.sh (build/.ws/devel).
#
# Uses the ROS master of ROS_MASTER_URI if one answers; otherwise starts roscore on
# BENCH_ROS_PORT (default 11311) and stops it again at the end. bench_sim_node starts (and
# stops) one sim_node per env count itself. Extra arguments go to bench_sim_node, e.g.
#   bench/run_sim_bench.sh --envs 16 --seconds 5 --visualize 1
# Environment: BENCH_SIM_NODE (the benchmark binary), BENCH_ROS_PORT.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws="$root/build/.ws"
bin=${BENCH_SIM_NODE:-$ws/devel/lib/gail_vr/bench_sim_node}
[ -x "$bin" ] || { echo "run_sim_bench: no bench_sim_node at $bin (run scripts/setup.sh)" >&2; exit 1; }
export PATH=/usr/bin:$PATH  # roscore is Python: Debian's interpreter, not a pyenv one
set +u
source "$ws/devel/setup.bash"
set -u

started=""
cleanup() {
  if [ -n "$started" ]; then
    kill -TERM "$started" 2>/dev/null || true
    wait "$started" 2>/dev/null || true
  fi
}
trap cleanup EXIT

if ! rosnode list >/dev/null 2>&1; then
  port=${BENCH_ROS_PORT:-11311}
  export ROS_MASTER_URI=http://localhost:$port
  if ! rosnode list >/dev/null 2>&1; then
    log=$(mktemp /tmp/run_sim_bench_roscore.XXXXXX.log)
    echo "run_sim_bench: starting roscore on port $port (log $log)" >&2
    roscore -p "$port" >"$log" 2>&1 &
    started=$!
    for _ in $(seq 100); do
      rosnode list >/dev/null 2>&1 && break
      kill -0 "$started" 2>/dev/null || { echo "run_sim_bench: roscore failed:" >&2; cat "$log" >&2; exit 1; }
      sleep 0.1
    done
  fi
fi
echo "run_sim_bench: master ${ROS_MASTER_URI:-http://localhost:11311}, $bin $*" >&2
"$bin" "$@"
