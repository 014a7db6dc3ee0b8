#!/usr/bin/env bash
# Installs gail_vr's Debian packages (once), creates the catkin workspace build/.ws with the
# repository as build/.ws/src/gail_vr, and builds it in Release. Idempotent; run as root on a
# fresh Debian 12 machine. Afterwards: source build/.ws/devel/setup.bash
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  build-essential cmake git
  catkin python3-catkin-pkg ros-core-dev rosbash ros-message-generation ros-message-runtime
  libroscpp-dev librosbag-dev librostest-dev python3-rostest python3-roslaunch python3-rostopic python3-rosbag
  python3-rosmaster python3-rosnode python3-rosservice python3-rosgraph
  # Python message classes of every type the nodes publish or serve, for rostopic echo / rosservice call
  python3-std-msgs python3-std-srvs python3-sensor-msgs python3-geometry-msgs python3-visualization-msgs
  python3-diagnostic-msgs python3-tf2-msgs python3-rosgraph-msgs python3-roscpp-msg
  libstd-msgs-dev libstd-srvs-dev libsensor-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev
  libdiagnostic-msgs-dev libtf2-dev libtf2-ros-dev libtf2-msgs-dev libroslib-dev libros-rosgraph-msgs-dev
  libmujoco-dev libmujoco-samples libqhull-dev
  liburdfdom-dev liburdfdom-headers-dev libeigen3-dev
  googletest libgtest-dev libbenchmark-dev
  clang-format python3-setuptools python3-torch python3-onnx python3-opencv gnuplot-nox python3-numpy python3-matplotlib python3-tk python3-rospy python3-yaml python3-pytest
  rviz xvfb x11-apps
  # the scheduler tests (test/python/test_scheduler.py): a one-node Slurm with munge, GNU parallel
  slurmctld slurmd slurm-client munge parallel
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  [ "$(id -u)" = 0 ] || { echo "setup: run as root to install packages" >&2; exit 1; }
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The machine's first python3 may be a pyenv interpreter without catkin_pkg: build with /usr/bin first.
export PATH=/usr/bin:$PATH
# The workspace sits in a dot directory: roslaunch's resource search skips those. Its package
# directory holds one symlink per top-level entry of the repository, build/ left out, so that
# nothing that walks the package (rosrun's find -L, roslaunch) loops back into the workspace.
ws="$root/build/.ws"
pkg="$ws/src/gail_vr"
mkdir -p "$ws/src"
[ -L "$pkg" ] && rm "$pkg"  # a workspace made before: the package was one link to the repository
mkdir -p "$pkg"
for entry in "$root"/* "$root"/.[!.]*; do
  name=$(basename "$entry")
  case $name in build|.git|'.[!.]*') continue ;; esac
  [ -e "$entry" ] && ln -sfn "$entry" "$pkg/$name"
done
for link in "$pkg"/*; do [ -e "$link" ] || rm -f "$link"; done  # entries removed from the repository
set +u
source /opt/ros/*/setup.bash 2>/dev/null || true
set -u
cd "$ws"
# This machine's build: tuned for its CPU (the studies' numbers were made so) and with the benchmarks.
catkin_make -DCMAKE_BUILD_TYPE=Release -DGAIL_VR_NATIVE=ON -DGAIL_VR_BENCHMARKS=ON -j"$(nproc)" "$@"
