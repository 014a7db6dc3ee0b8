#!/usr/bin/env bash
# Sets up and builds (scripts/setup.sh), then builds and runs every test (gtest, rostest, pytest)
# and prints the pass/fail counts. Exits non-zero on any failure or when no test ran.
#   scripts/test.sh --asan   the same suite against a second build with AddressSanitizer and
#                            UBSan (build/.ws/build_asan, devel_asan; any report fails its test)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
export PATH=/usr/bin:$PATH
ws="$root/build/.ws"
build=build devel=devel
args=()
if [ "${1:-}" = --asan ]; then
  build=build_asan devel=devel_asan
  args=(--build "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCATKIN_DEVEL_PREFIX="$ws/$devel"
        "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
  # roscpp's and MuJoCo's singletons are never freed: leaks at exit are not ours to report.
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
fi
results="$ws/$build/test_results"
rm -rf "$results"
cd "$ws"
set +u
source /opt/ros/*/setup.bash 2>/dev/null || true
if [ "$build" != build ]; then
  # catkin snapshots the environment at configure time: without the devel space's Python
  # directory there, its cached PYTHONPATH is empty and the Python tests cannot load gail_vr's
  # messages. Make it first, and configure again (cheap) so that an older cache is replaced.
  mkdir -p "$ws/$devel/lib/python3/dist-packages"
  catkin_make "${args[@]}" --force-cmake -j"$(nproc)"
fi
# The install space of catkin_make_isolated (build/.ws_isolated/install_isolated), the second one
# test/python/test_install.py runs from: a workspace of its own on the same package directory,
# built before the devel space is sourced, as on a machine without it.
iso="$root/build/.ws_isolated"
mkdir -p "$iso/src"
ln -sfn "$ws/src/gail_vr" "$iso/src/gail_vr"
(cd "$iso" && catkin_make_isolated --install -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF -j"$(nproc)") \
  > "$iso/build.log" 2>&1 || { tail -50 "$iso/build.log"; exit 1; }
source "$devel/setup.bash"
set -u
source "$root/scripts/loopback.sh"
# The install space (build/.ws/install), which test/python/test_install.py runs a session from.
catkin_make install "${args[@]}" -j"$(nproc)" > "$ws/install.log" || { tail -50 "$ws/install.log"; exit 1; }
status=0
catkin_make run_tests "${args[@]}" -j"$(nproc)" || status=$?
python3 - "$results" <<'PY' || status=1
import glob, sys, xml.etree.ElementTree as ET
tests = failures = skipped = 0
bad = []
for f in sorted(glob.glob(sys.argv[1] + "/**/*.xml", recursive=True)):
    try:
        root = ET.parse(f).getroot()
    except ET.ParseError as e:  # a test binary that crashed mid-write
        tests += 1
        failures += 1
        bad.append(f"{f}: unreadable result file ({e})")
        continue
    for case in root.iter("testcase"):
        tests += 1
        if case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
        elif case.find("failure") is not None or case.find("error") is not None:
            failures += 1
            bad.append(f"{case.get('classname')}.{case.get('name')}")
for name in bad:
    print("FAILED:", name)
print(f"{tests - failures - skipped} passed, {failures} failed, {skipped} skipped")
sys.exit(1 if failures or tests == 0 else 0)
PY
exit $status
