#!/usr/bin/env bash
# The main job: set up, then a GAIL-VR training session on the shipped hopper demonstrations
# (scripts/train: roslaunch gail_vr train.launch, sim_node + demo_node + trainer_node), with a
# progress line per iteration and, at the end, the normalized score and the paths of the plots.
# Extra arguments go to train.launch (e.g. seed:=3 total_env_steps:=2000000 rviz:=true).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" > /tmp/gail_vr_setup.log 2>&1 || { tail -50 /tmp/gail_vr_setup.log; exit 1; }
export PATH=/usr/bin:$PATH
set +u
source "$root/build/.ws/devel/setup.bash"
set -u
source "$root/scripts/loopback.sh"
out=${GAIL_VR_OUTPUT:-$root/build/runs/hopper_gail_vr}
rm -rf "$out"
start=$(date +%s)
# scripts/train is train.launch exiting with the trainer's status (roslaunch's own is 0 either way).
status=0
"$root/scripts/train" task:=hopper algo:=gail_vr seed:=1 output_dir:="$out" "$@" || status=$?
[ $status = 0 ] || { echo "run_demo: the session failed (exit status $status)" >&2; exit $status; }
[ -f "$out/result.txt" ] || { echo "run_demo: the session ended without a result" >&2; exit 1; }
echo
echo "=== run_demo: GAIL-VR on hopper finished in $(( $(date +%s) - start )) s ==="
cat "$out/result.txt"
# The README quotes this run's score; say how this machine's compares (another CPU rounds differently).
quoted=$(grep -o 'normalized score [0-9.]*\*\*' "$root/README.md" | head -1 | grep -o '[0-9][0-9.]*' || true)
got=$(grep -o 'normalized score [0-9.-]*' "$out/result.txt" | grep -o -- '-\?[0-9][0-9.]*' || true)
if [ -n "$quoted" ] && [ -n "$got" ] && [ $# = 0 ]; then
  if awk -v a="$quoted" -v b="$got" 'BEGIN { d = a - b; exit !(d < 0.1 && d > -0.1) }'; then
    echo "run_demo: README.md quotes normalized score $quoted for this run; this machine gives $got (within 0.1)"
  else
    echo "run_demo: README.md quotes normalized score $quoted for this run; this machine gives $got: more than 0.1 apart" >&2
  fi
fi
