"""export_policy: the numpy forward pass of docs/DEPLOY.md, run as written on the exported .npz,
gives policy_node's mean actions (~get_actions, clipped to the control range) to 1e-9 on 1000
observations of the shipped demonstration bags, and the exported ONNX model, checked by the onnx
package and run by an independent runtime (OpenCV's DNN module), gives them to 1e-5 (float32),
for a PPO policy (the shipped hopper expert) and a squashed SAC actor (trained here on
inverted_pendulum); bad options are refused by name."""

import os
import re
import signal
import subprocess
import time

import cv2
import numpy as np
import onnx
import pytest
import rosbag
import yaml

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env


def deploy_snippet():
    text = open(os.path.join(package_dir, "docs", "DEPLOY.md")).read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1, blocks
    return blocks[0]


def observations(task, n=1000):
    with rosbag.Bag(os.path.join(package_dir, "data", "demos", f"{task}.bag")) as bag:
        obs = [m.observation for _, m, _ in bag.read_messages(topics=["/expert/transition"])]
    assert len(obs) >= n, len(obs)
    return np.array(obs[:n])


def served_actions(tmp_path, checkpoint, obs):
    """policy_node's ~get_actions answer (the mean actions) for the rows of obs."""
    port = free_port()
    env = ros_env(port, tmp_path / "ros_log")
    core = subprocess.Popen(["roscore", "-p", str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, env=env, start_new_session=True)
    node = subprocess.Popen(["rosrun", "gail_vr", "policy_node", "__name:=policy", f"_policy:={checkpoint}",
                             "_serve:=true"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, env=env, text=True, start_new_session=True)

    def call(rows):  # one request per 100 rows: a command-line argument holds at most 128 KiB
        request = yaml.safe_dump({"obs_dim": rows.shape[1], "observations": [float(x) for x in rows.ravel()]},
                                 default_flow_style=True, width=1 << 30).strip()
        p = subprocess.run(["rosservice", "call", "/policy/get_actions", request], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env, timeout=60, text=True)
        return p.returncode, p.stdout

    try:
        for _ in range(60):  # until the node serves
            code, answer = call(obs[:1])
            if code == 0:
                break
            time.sleep(0.5)
        assert code == 0, answer[-2000:]
        actions = []
        for first in range(0, len(obs), 100):
            code, answer = call(obs[first:first + 100])
            assert code == 0, answer[-2000:]
            reply = yaml.safe_load(answer)
            actions.append(np.array(reply["actions"]).reshape(-1, reply["act_dim"]))
        return np.vstack(actions)
    finally:
        os.killpg(node.pid, signal.SIGINT)
        node.communicate(timeout=30)
        os.killpg(core.pid, signal.SIGINT)
        core.wait(timeout=30)


def export(checkpoint, output, *args):
    return subprocess.run(["rosrun", "gail_vr", "export_policy", "--policy", str(checkpoint), "--output", str(output),
                           *args], capture_output=True, text=True, timeout=120)


def sac_checkpoint(tmp_path):
    out = tmp_path / "ip_sac.ck"
    r = subprocess.run(["rosrun", "gail_vr", "train_expert", "--task", "inverted_pendulum", "--algo", "sac",
                        "--steps", "1500", "--learning-starts", "500", "--num-envs", "1", "--threads", "1",
                        "--hidden", "32,32", "--output", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    return out


@pytest.mark.parametrize("task,low,high", [("hopper", -1.0, 1.0), ("inverted_pendulum", -3.0, 3.0)])
def test_the_documented_numpy_forward_pass_gives_the_packages_actions(tmp_path, task, low, high):
    checkpoint = (os.path.join(package_dir, "data", "experts", "hopper.ck") if task == "hopper"
                  else sac_checkpoint(tmp_path))
    npz = tmp_path / "policy.npz"
    r = export(checkpoint, npz)
    assert r.returncode == 0, r.stderr
    kind = "a Gaussian" if task == "hopper" else "a squashed"
    assert f"wrote {npz}: {kind} policy of task {task}" in r.stdout, r.stdout
    scope = {}
    exec(deploy_snippet().replace('"hopper_policy.npz"', repr(str(npz))), scope)
    p = scope["p"]
    assert (p["action_low"] == low).all() and (p["action_high"] == high).all()
    assert (p["squash_low"].size > 0) == (task != "hopper")
    obs = observations(task)
    ours = np.clip(served_actions(tmp_path, checkpoint, obs), low, high)
    theirs = scope["act"](obs)
    assert theirs.shape == ours.shape
    assert np.abs(theirs - ours).max() <= 1e-9, np.abs(theirs - ours).max()
    assert np.abs(ours).max() > 0.1  # the actions are not all zero
    assert np.allclose(scope["act"](obs[0]), theirs[0], rtol=0, atol=1e-12)  # one observation as a vector

    model = tmp_path / "policy.onnx"
    r = export(checkpoint, model, "--format", "onnx")
    assert r.returncode == 0, r.stderr
    assert f"wrote {model}: {kind} policy of task {task}" in r.stdout and "ONNX opset 11" in r.stdout, r.stdout
    onnx.checker.check_model(onnx.load(str(model)))
    net = cv2.dnn.readNetFromONNX(str(model))
    net.setInput(obs.astype(np.float32))
    runtime = net.forward()
    assert runtime.shape == ours.shape
    assert np.abs(runtime - ours).max() <= 1e-5, np.abs(runtime - ours).max()


def test_bad_options_are_refused_by_name(tmp_path):
    expert = os.path.join(package_dir, "data", "experts", "hopper.ck")
    r = export(expert, tmp_path / "p.pt", "--format", "torchscript")
    assert r.returncode == 1 and "export_policy: --format 'torchscript' is not known (npz | onnx)" in r.stderr, r.stderr
    r = export(expert, tmp_path / "missing" / "p.npz")
    assert r.returncode == 1 and f"cannot write {tmp_path / 'missing' / 'p.npz'}" in r.stderr, r.stderr
    r = export(expert, tmp_path / "p.npz", "--task", "walker2d")
    assert r.returncode == 1 and "was trained on 'hopper', --task is 'walker2d'" in r.stderr, r.stderr
    assert not (tmp_path / "p.npz").exists()
