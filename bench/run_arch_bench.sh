#!/usr/bin/env bash
# What -march=native buys (GAIL_VR_NATIVE, on in scripts/setup.sh, off by default): builds the
# learner benchmarks (bench_core, bench_offpolicy) twice more beside scripts/setup.sh's native build,
# portable (the compiler's x86-64 baseline, the default of a plain catkin_make) and -march=x86-64-v3
# (AVX2 and FMA: x86 CPUs since about 2015), then runs the three interleaved, 3 rounds, and prints
# each benchmark's median time and its ratio to native. Needs the build of scripts/setup.sh and an
# idle machine; about 10 minutes on 2 cores, most of it compiling.
#   bench/run_arch_bench.sh [OUT_DIR]      (default build/arch_bench)
set -eo pipefail  # not -u: ROS's setup.bash reads unset variables
root="$(cd "$(dirname "$0")/.." && pwd)"
out=${1:-$root/build/arch_bench}
export PATH=/usr/bin:$PATH
source "$root/build/.ws/devel/setup.bash"
native="$root/build/.ws/devel/lib/gail_vr"
mkdir -p "$out"
for variant in portable x86-64-v3; do
  flags=""
  [ "$variant" = portable ] || flags="-march=$variant"
  cmake -S "$root/build/.ws/src/gail_vr" -B "$out/$variant" -DCMAKE_BUILD_TYPE=Release -DGAIL_VR_NATIVE=OFF \
    -DGAIL_VR_BENCHMARKS=ON -DCATKIN_ENABLE_TESTING=OFF -DCATKIN_DEVEL_PREFIX="$out/$variant/devel" \
    -DCMAKE_CXX_FLAGS="$flags" > "$out/$variant.cmake.log"
  make -C "$out/$variant" -j"$(nproc)" bench_core bench_offpolicy > "$out/$variant.make.log"
done
filter='PpoEpoch|DiscEpoch|MlpForwardBackward/h64/b2048|MlpForward/h64/b2048|SacUpdate/h256|Td3Update/h256|Sgemm'
rm -f "$out"/*.json
for round in 1 2 3; do
  for variant in native portable x86-64-v3; do
    bin=$native
    [ "$variant" = native ] || bin="$out/$variant/devel/lib/gail_vr"
    for bench in bench_core bench_offpolicy; do
      # Its own libgail_vr_core first: the devel space's on LD_LIBRARY_PATH is native, and a
      # portable binary on a native library crashes (Eigen's objects differ in alignment).
      LD_LIBRARY_PATH="$(dirname "$bin"):$LD_LIBRARY_PATH" "$bin/$bench" --benchmark_filter="$filter" --benchmark_min_time=0.3 --benchmark_format=json \
        > "$out/${bench}_${variant}_$round.json"
    done
  done
done
python3 - "$out" <<'PY'
import collections, glob, json, os, statistics, sys
unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
times = collections.defaultdict(lambda: collections.defaultdict(list))
for path in glob.glob(os.path.join(sys.argv[1], "*.json")):
    variant = os.path.basename(path).rsplit("_", 2)[1]
    for b in json.load(open(path))["benchmarks"]:
        times[b["name"]][variant].append(b["real_time"] * unit[b["time_unit"]])
print(f"{'benchmark':32s} {'native ms':>10s} {'portable':>10s} {'x86-64-v3':>10s}   portable/native  v3/native")
for name in sorted(times):
    m = {v: statistics.median(t) for v, t in times[name].items()}
    print(f"{name:32s} {m['native']:10.3f} {m['portable']:10.3f} {m['x86-64-v3']:10.3f}   "
          f"{m['portable'] / m['native']:15.2f} {m['x86-64-v3'] / m['native']:10.2f}")
PY
