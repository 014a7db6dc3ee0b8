#!/usr/bin/env bash
# Trains each algorithm with each seed on one task (train.launch, in-process simulation, the
# shipped demonstrations) and prints one table row per run from its result.txt, then the mean
# normalized score per algorithm. The runs' outputs stay in build/runs/compare_<task>/.
#   scripts/compare_algorithms.sh [TASK] [ALGOS] [SEEDS] [roslaunch args...]
#   scripts/compare_algorithms.sh hopper "gail gail_vr" "1 2 3"
# Needs the build of scripts/setup.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
task=${1:-hopper}
algos=${2:-gail gail_vr}
seeds=${3:-1 2 3}
shift $(( $# < 3 ? $# : 3 ))
export PATH=/usr/bin:$PATH
set +u
source "$root/build/.ws/devel/setup.bash"
set -u
out_root=$root/build/runs/compare_$task
mkdir -p "$out_root"
table=$out_root/table.md
echo "| task | algorithm | seed | env steps | policy return | normalized score | wall s |" > "$table"
echo "|---|---|---:|---:|---|---:|---:|" >> "$table"
for algo in $algos; do
  for seed in $seeds; do
    out=$out_root/${algo}_$seed
    rm -rf "$out"
    start=$(date +%s)
    # The session ends when the trainer does (required node): roslaunch then reports it as "died".
    roslaunch gail_vr train.launch task:="$task" algo:="$algo" seed:="$seed" sim_mode:=in_process \
      output_dir:="$out" "$@" > "$out_root/${algo}_$seed.log" 2>&1 || true
    [ -f "$out/result.txt" ] || { echo "compare: $algo seed $seed ended without a result (see $out_root/${algo}_$seed.log)" >&2; exit 1; }
    steps=$(sed -n 's/.* seed [0-9]*, \([0-9]*\) env steps.*/\1/p' "$out/result.txt")
    ret=$(sed -n 's/^policy return \([^ ]* +- [^ ]*\).*/\1/p' "$out/result.txt")
    score=$(sed -n 's/^normalized score //p' "$out/result.txt")
    echo "| $task | $algo | $seed | $steps | $ret | $score | $(( $(date +%s) - start )) |" | tee -a "$table"
  done
done
echo
for algo in $algos; do
  grep "| $algo |" "$table" | awk -F'|' -v a="$algo" '{s += $7; n++} END {printf "%s: mean normalized score %.3f over %d seeds\n", a, s / n, n}'
done | tee -a "$table"
