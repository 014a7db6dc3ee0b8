#!/usr/bin/env bash
# End-to-end GAIL-VR benchmark (bench/bench_e2e.cpp): env-steps/s of full training iterations
# with the default hopper + gail_vr configuration, in-process, through one sim_node with 16 envs
# and through two sim_nodes with 8 each, beside a bare env loop of 16 envs; prints the medians
# and the ratios in-process / bare, one node / in-process, two nodes / one node.
# Builds nothing: bench_e2e and sim_node come from scripts/setup.sh (build/.ws/devel).
#
# Always starts a private ROS master on a free port (BENCH_ROS_PORT to choose one) and stops it
# at the end, so it never touches a session running on another master; loads
# config/tasks/$TASK.yaml and config/algorithms/gail_vr.yaml into /bench_e2e/trainer there.
# Extra arguments go to bench_e2e, e.g.  bench/run_e2e_bench.sh --rounds 9 --threads 1
# Environment: BENCH_E2E (the benchmark binary), BENCH_ROS_PORT, TASK (default hopper).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws="$root/build/.ws"
bin=${BENCH_E2E:-$ws/devel/lib/gail_vr/bench_e2e}
task=${TASK:-hopper}
[ -x "$bin" ] || { echo "run_e2e_bench: no bench_e2e at $bin (run scripts/setup.sh)" >&2; exit 1; }
export PATH=/usr/bin:$PATH  # rosmaster is Python: Debian's interpreter, not a pyenv one
set +u
source "$ws/devel/setup.bash"
set -u

port=${BENCH_ROS_PORT:-$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')}
export ROS_MASTER_URI=http://localhost:$port
log=$(mktemp /tmp/run_e2e_bench_master.XXXXXX.log)
rosmaster --core -p "$port" >"$log" 2>&1 &
master=$!
cleanup() {
  # SIGTERM: a background job of a non-interactive shell ignores SIGINT, and so does rosmaster then.
  kill -TERM "$master" 2>/dev/null || true
  wait "$master" 2>/dev/null || true
  rm -f "$log"
}
trap cleanup EXIT
for _ in $(seq 100); do
  rosparam list >/dev/null 2>&1 && break
  kill -0 "$master" 2>/dev/null || { echo "run_e2e_bench: rosmaster failed:" >&2; cat "$log" >&2; exit 1; }
  sleep 0.1
done
rosparam load "$root/config/tasks/$task.yaml" /bench_e2e/trainer
rosparam load "$root/config/algorithms/gail_vr.yaml" /bench_e2e/trainer
echo "run_e2e_bench: private master $ROS_MASTER_URI, $bin --task $task $*" >&2
"$bin" --task "$task" --params /bench_e2e/trainer "$@"
