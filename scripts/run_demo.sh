#!/usr/bin/env bash
# The main job. Until the trainer node lands (issue 5) this runs the in-process learning check
# that exists: PPO and GAIL-VR on the 1-D point mass of test/ with its scripted PD expert.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root/build/ws"
PATH=/usr/bin:$PATH make -C build test_core -j"$(nproc)" >/dev/null
echo "run_demo: the MuJoCo training session arrives with the trainer node (issue 5);"
echo "run_demo: running the in-process PPO / GAIL-VR learning checks on the point mass instead."
./devel/lib/gail_vr/test_core --gtest_filter='Trainer.PpoLearns*:Trainer.GailVr*'
