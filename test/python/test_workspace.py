"""The catkin workspace of scripts/setup.sh: a ROS user's commands print their own output only."""

import os
import subprocess

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))


def test_rosrun_prints_no_find_warnings():
    # The package directory once linked back to the repository that holds the workspace, and
    # rosrun's `find -L` reported the loop twice on every call.
    bag = os.path.join(package_dir, "data", "demos", "reacher.bag")
    r = subprocess.run(["rosrun", "gail_vr", "inspect_demonstrations", bag], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert "task:          reacher" in r.stdout


def test_package_resolves_to_the_workspace_without_its_build_tree():
    pkg = subprocess.run(["rospack", "find", "gail_vr"], capture_output=True, text=True, check=True).stdout.strip()
    assert os.path.exists(os.path.join(pkg, "package.xml"))
    assert not os.path.exists(os.path.join(pkg, "build"))
