#!/usr/bin/env bash
# Sets up and builds (scripts/setup.sh), then builds and runs every test (gtest, rostest, pytest)
# and prints the pass/fail counts. Exits non-zero on any failure or when no test ran.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
export PATH=/usr/bin:$PATH
ws="$root/build/.ws"
results="$ws/build/test_results"
rm -rf "$results"
cd "$ws"
set +u
source devel/setup.bash
set -u
source "$root/scripts/loopback.sh"
status=0
catkin_make run_tests -j"$(nproc)" || status=$?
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
