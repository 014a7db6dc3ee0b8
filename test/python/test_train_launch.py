"""train.launch with its demonstrations played live: `rosbag play` of the shipped bag feeds a live
demo_node and the session trains on what arrived (a short inverted_pendulum gail run)."""

import os
import subprocess
import sys

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env


def test_a_session_trains_on_a_rosbag_play(tmp_path):
    port = free_port()
    out = tmp_path / "run"
    env = ros_env(port, tmp_path / "ros_log")
    cmd = ["roslaunch", "-p", str(port), "gail_vr", "train.launch", "task:=inverted_pendulum", "algo:=gail",
           "seed:=1", "sim_mode:=in_process", "demo_mode:=live", "play_rate:=20", "num_trajectories:=2", "num_envs:=2",
           "num_threads:=1", "total_env_steps:=4096", f"output_dir:={out}",
           f"params:={os.path.join(package_dir, 'test', 'trainer', 'tiny.yaml')}"]
    log = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                         env=env, timeout=240, text=True).stdout
    result = (out / "result.txt").read_text() if (out / "result.txt").exists() else ""
    assert "task inverted_pendulum, algorithm gail, seed 1" in result, log[-3000:]
    assert "demonstrations: 2 trajectories" in log, log[-3000:]
    assert "serving demonstrations" in log and "sources:       live /expert/transition" in log, log[-3000:]
    assert "normalized score" in result
