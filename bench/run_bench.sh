#!/usr/bin/env bash
# Learner benchmark: gail_vr_core (bench_core, double precision) against the same shapes in
# PyTorch (bench/bench_torch.py), both on one thread. Builds nothing: bench_core comes from the
# catkin build of scripts/setup.sh, or from BENCH_CORE=/path/to/bench_core.
#
# Prints one table: case, ours (us), PyTorch float32 (us), ratio torch/ours (> 1: we are faster),
# PyTorch float64 and its ratio, whether the float32 ratio meets the target, and the geometric
# means. Medians throughout (bench_core: 5 repetitions; bench_torch: 5 runs). About a minute.
#
# Environment: BENCH_CORE (binary), BENCH_REPS (5), BENCH_MIN_TIME (0.2 s per repetition),
# BENCH_CLOCK (wall: wall-clock times, the default; cpu: CPU times of both, for a machine shared
# with other jobs, where wall times include the time spent waiting for a CPU),
# TORCH_DTYPES (float32,float64), BENCH_TARGET (3), BENCH_CPU (pin both to this CPU with taskset),
# BENCH_KEEP (directory to keep the raw core.json / torch.json in), BENCH_FROM (run nothing, print
# the table of such a directory; BENCH_CLOCK must match the run), TORCH_LD_LIBRARY_PATH (for
# the torch run only, e.g. a directory with an optimized libblas.so.3: Debian's python3-torch
# calls the system libblas.so.3, the netlib reference BLAS unless OpenBLAS/BLIS is installed).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${BENCH_CORE:-$root/build/.ws/devel/lib/gail_vr/bench_core}
py=/usr/bin/python3  # Debian's interpreter has python3-torch; the first python3 on PATH may not
"$py" -c 'import torch' 2>/dev/null || { echo "run_bench: $py cannot import torch (apt install python3-torch)" >&2; exit 1; }

# One thread everywhere (our Eigen code is single-threaded; torch.set_num_threads(1) as well).
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 EIGEN_DONT_PARALLELIZE=1
pin=()
[ -n "${BENCH_CPU:-}" ] && pin=(taskset -c "$BENCH_CPU")

if [ -n "${BENCH_FROM:-}" ]; then
  out=$BENCH_FROM  # run nothing: print the table of an earlier BENCH_KEEP directory
else
  [ -x "$bin" ] || { echo "run_bench: no bench_core at $bin (run scripts/setup.sh, or set BENCH_CORE=/path)" >&2; exit 1; }
  if [ -n "${BENCH_KEEP:-}" ]; then
    out=$BENCH_KEEP
    mkdir -p "$out"
  else
    out=$(mktemp -d)
    trap "rm -rf '$out'" EXIT  # this temporary directory, fixed now
  fi

  echo "run_bench: $bin" >&2
  "${pin[@]}" "$bin" --benchmark_format=json --benchmark_repetitions="${BENCH_REPS:-5}" \
    --benchmark_report_aggregates_only=true --benchmark_min_time="${BENCH_MIN_TIME:-0.2}" >"$out/core.json"

  echo "run_bench: bench_torch.py (${TORCH_DTYPES:-float32,float64})" >&2
  # The environment may tune OpenBLAS for another machine; not for the torch run.
  torch_env=(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE)
  [ -n "${TORCH_LD_LIBRARY_PATH:-}" ] && torch_env+=(LD_LIBRARY_PATH="$TORCH_LD_LIBRARY_PATH")
  "${torch_env[@]}" "${pin[@]}" "$py" "$root/bench/bench_torch.py" \
    --dtypes "${TORCH_DTYPES:-float32,float64}" --runs "${BENCH_REPS:-5}" --clock "${BENCH_CLOCK:-wall}" \
    >"$out/torch.json"
fi

"$py" - "$out/core.json" "$out/torch.json" "${BENCH_TARGET:-3}" "${BENCH_CLOCK:-wall}" <<'EOF'
import json, math, sys

core_path, torch_path, target, clock = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
field = "cpu_time" if clock == "cpu" else "real_time"
core = json.load(open(core_path))
scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
ours = {}
for b in core["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
        ours[b["run_name"]] = b[field] * scale[b["time_unit"]]
torch_res = json.load(open(torch_path))
res = torch_res["results"]
f32, f64 = res.get("float32", {}), res.get("float64", {})

ctx = core.get("context", {})
print(f"machine: {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, "
      f"load average {' '.join('%.2f' % x for x in ctx.get('load_avg', []))}; one thread each; "
      f"{'CPU' if clock == 'cpu' else 'wall-clock'} medians")
print(f"ours: double, {ctx.get('executable', 'bench_core')}; "
      f"torch {torch_res['torch']} threads={torch_res['threads']}, BLAS {torch_res.get('blas', '?')}")
print()
hdr = f"{'case':32} {'ours us':>10} {'torch f32 us':>13} {'f32/ours':>9} {'torch f64 us':>13} {'f64/ours':>9}  >={target:g}x"
print(hdr)
print("-" * len(hdr))
r32, r64 = [], []
fmt = lambda v, spec: format(v, spec) if v is not None else "-"
for name, us in ours.items():
    t32, t64 = f32.get(name), f64.get(name)
    a = t32 / us if t32 else None
    b = t64 / us if t64 else None
    if a: r32.append(a)
    if b: r64.append(b)
    ok = "-" if a is None else ("yes" if a >= target else "NO")
    print(f"{name:32} {us:10.1f} {fmt(t32, '13.1f'):>13} {fmt(a, '9.2f'):>9} {fmt(t64, '13.1f'):>13} "
          f"{fmt(b, '9.2f'):>9}  {ok}")
missing = sorted(set(f32) - set(ours))
print("-" * len(hdr))
gm = lambda r: math.exp(sum(map(math.log, r)) / len(r)) if r else None
met = sum(x >= target for x in r32)
g32, g64 = gm(r32), gm(r64)
print(f"{'geometric mean':32} {'':10} {'':13} {fmt(g32, '9.2f'):>9} {'':13} {fmt(g64, '9.2f'):>9}  "
      f"{'-' if g32 is None else ('yes' if g32 >= target else 'NO')}")
print(f"cases meeting the {target:g}x target (float32): {met}/{len(r32)}")
if missing:
    print("torch cases without a bench_core counterpart: " + ", ".join(missing))
EOF
