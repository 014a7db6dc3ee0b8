"""DAgger through ROS: train.launch algo:=dagger runs the shipped expert as a policy_node serving
~get_actions, and the trainer labels every visited state by calling it; the policy_node refuses a
bad request with its reason and keeps serving."""

import csv
import os
import signal
import subprocess
import sys
import time

import yaml

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env

EXPERT = os.path.join(package_dir, "data", "experts", "inverted_pendulum.ck")


def call(env, service, request, timeout=30):
    p = subprocess.run(["rosservice", "call", service, request], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       stdin=subprocess.DEVNULL, env=env, timeout=timeout, text=True)
    return p.returncode, p.stdout


def test_a_dagger_session_asks_the_expert_node(tmp_path):
    port = free_port()
    out = tmp_path / "run"
    env = ros_env(port, tmp_path / "ros_log")
    cmd = ["roslaunch", "-p", str(port), "gail_vr", "train.launch", "task:=inverted_pendulum", "algo:=dagger",
           "seed:=1", "sim_mode:=in_process", "num_trajectories:=2", "num_envs:=2", "num_threads:=1",
           "total_env_steps:=1280", f"output_dir:={out}",
           f"params:={os.path.join(package_dir, 'test', 'trainer', 'tiny.yaml')}"]
    log = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                         env=env, timeout=240, text=True).stdout
    result = (out / "result.txt").read_text() if (out / "result.txt").exists() else ""
    assert "task inverted_pendulum, algorithm dagger, seed 1" in result, log[-3000:]
    assert "dagger: the expert is the service /expert/get_actions" in log, log[-3000:]
    rows = list(csv.DictReader(open(out / "progress.csv")))
    assert len(rows) == 10  # 1280 steps of 2 envs x 64
    # beta_decay 0.9 from 1; 2 envs x 64 steps, every 20th step from a random offset: 3 or 4 per env.
    assert [float(r["expert_share"]) for r in rows[:3]] == [1.0, 0.9, 0.81]
    pairs = [int(float(r["dataset_pairs"])) for r in rows]
    added = [b - a for a, b in zip(pairs, pairs[1:])]
    assert all(a in (6, 8) for a in added), pairs


def test_the_expert_node_answers_and_refuses_with_a_reason(tmp_path):
    port = free_port()
    env = ros_env(port, tmp_path / "ros_log")
    core = subprocess.Popen(["roscore", "-p", str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, env=env, start_new_session=True)
    node = subprocess.Popen(["rosrun", "gail_vr", "policy_node", "__name:=expert", f"_policy:={EXPERT}", "_serve:=true"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                            text=True, start_new_session=True)
    try:
        code, answer = 1, ""
        for _ in range(60):
            code, answer = call(env, "/expert/get_actions", "{obs_dim: 4, observations: [0, 0.1, 0, 0, 0.02, 0, 0, 0]}")
            if code == 0:
                break
            time.sleep(0.5)
        assert code == 0, answer
        reply = yaml.safe_load(answer)
        assert reply["act_dim"] == 1 and len(reply["actions"]) == 2, answer
        code, answer = call(env, "/expert/get_actions", "{obs_dim: 3, observations: [0, 0, 0]}")
        assert code != 0, answer
        code, answer = call(env, "/expert/get_actions", "{obs_dim: 4, observations: [0, 0, 0]}")
        assert code != 0, answer
        code, answer = call(env, "/expert/get_actions", "{obs_dim: 4, observations: [0, 0, 0, 0]}")
        assert code == 0, answer  # still serving
    finally:
        os.killpg(node.pid, signal.SIGINT)
        log = node.communicate(timeout=30)[0]
        os.killpg(core.pid, signal.SIGINT)
        core.wait(timeout=30)
    assert "refused: obs_dim 3, expected 4 (the policy's)" in log, log
    assert "refused: observations has 3 values, expected a positive multiple of obs_dim 4" in log, log
    assert "answered 2 requests" in log, log
