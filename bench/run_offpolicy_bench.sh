#!/usr/bin/env bash
# Off-policy update benchmark: bench_offpolicy (gail_vr_core's float32 SAC and TD3 updates) against
# the same updates in PyTorch float32 (bench/bench_torch_offpolicy.py), one thread each, in one
# run, and against the machine's limit: each update's FLOP count (bench_offpolicy.cpp says how it
# is counted) divided by the faster of the two sgemm rates measured here (Eigen's and torch's BLAS).
# Debian's python3-torch calls the system libblas.so.3: install libopenblas0-pthread so that it is
# OpenBLAS (the netlib reference BLAS is several times slower). Medians of 5. About a minute.
#
# Prints: case, ours (us), torch (us), torch / ours (> 1: we are faster), the target ratio, the
# update at the FLOP limit (us) and ours / limit (1: the machine's limit; target <= 1.5 at h256).
# Environment: BENCH_OFFPOLICY (binary), BENCH_CLOCK (wall | cpu), BENCH_CPU (taskset pin).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${BENCH_OFFPOLICY:-$root/build/.ws/devel/lib/gail_vr/bench_offpolicy}
py=/usr/bin/python3
"$py" -c 'import torch' 2>/dev/null || { echo "run_offpolicy_bench: $py cannot import torch (apt install python3-torch)" >&2; exit 1; }
[ -x "$bin" ] || { echo "run_offpolicy_bench: no bench_offpolicy at $bin (run scripts/setup.sh)" >&2; exit 1; }
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 EIGEN_DONT_PARALLELIZE=1
pin=()
[ -n "${BENCH_CPU:-}" ] && pin=(taskset -c "$BENCH_CPU")
out=$(mktemp -d)
trap "rm -rf '$out'" EXIT
blas=$(readlink -f /usr/lib/x86_64-linux-gnu/libblas.so.3 || echo unknown)
echo "run_offpolicy_bench: $bin; torch's BLAS: $blas" >&2
"${pin[@]}" "$bin" --benchmark_format=json --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.5 >"$out/core.json"
"${pin[@]}" "$py" "$root/bench/bench_torch_offpolicy.py" --clock "${BENCH_CLOCK:-wall}" >"$out/torch.json"

"$py" - "$out/core.json" "$out/torch.json" "${BENCH_CLOCK:-wall}" <<'PY'
import json, sys
core_path, torch_path, clock = sys.argv[1:4]
field = "cpu_time" if clock == "cpu" else "real_time"
scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
ours, flops = {}, {}
for b in json.load(open(core_path))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    name = b["run_name"]
    ours[name] = b[field] * scale[b["time_unit"]]
    flops[name] = b.get("flops", 0)
torch = json.load(open(torch_path))["results"]
rate = max(flops["Sgemm/n256"] / ours["Sgemm/n256"], flops["Sgemm/n256"] / torch["Sgemm/n256"])  # flop per us
print(f"sgemm 256^3: ours {flops['Sgemm/n256'] / ours['Sgemm/n256'] / 1e3:.1f} GFLOP/s, "
      f"torch {flops['Sgemm/n256'] / torch['Sgemm/n256'] / 1e3:.1f} GFLOP/s (the limit takes the faster)")
print("| case | ours (us) | torch f32 (us) | torch / ours | target | at the FLOP limit (us) | ours / limit |")
print("|---|---:|---:|---:|---:|---:|---:|")
for name in ("SacUpdate/h64/b256", "SacUpdate/h256/b256", "Td3Update/h64/b256", "Td3Update/h256/b256"):
    target = 5 if "h64" in name else 2
    limit = flops[name] / rate
    r = torch[name] / ours[name]
    print(f"| {name} | {ours[name]:.0f} | {torch[name]:.0f} | {r:.2f} {'ok' if r >= target else 'MISS'} | {target} "
          f"| {limit:.0f} | {ours[name] / limit:.2f}{' ok' if 'h64' in name or ours[name] / limit <= 1.5 else ' MISS'} |")
PY
