"""sac and td3 through train.launch (scripts/train): without demonstrations or a demo_node, in-process
and through a sim_node, with the off-policy statistics in progress.csv and the result's
evaluation; a resumed td3 session continues the straight session's rows bit for bit; a bad replay
setting stops the trainer naming the key."""

import csv
import os
import signal
import subprocess
import sys

import pytest

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env

TRAIN = os.path.join(package_dir, "scripts", "train")
# Small networks and short iterations: 250 env steps each, updates from the 500th step.
# (The other algorithm's section would be refused: sac/ is sac's alone.)
SMALL = "num_steps: 250\nreplay: {{learning_starts: 500, batch_size: 64}}\n{algo}: {{hidden: [32, 32]}}\n"


def run(tmp_path, name, algo, steps, *args):
    params = tmp_path / "small.yaml"
    params.write_text(SMALL.format(algo=algo))
    port = free_port()
    cmd = [TRAIN, "-p", str(port), "task:=inverted_pendulum", f"algo:={algo}", "seed:=2", "num_envs:=1",
           "num_threads:=1", f"total_env_steps:={steps}", f"output_dir:={tmp_path / name}", f"params:={params}", *args]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                         env=ros_env(port, tmp_path / "ros_log"), text=True, start_new_session=True)
    try:
        out, err = p.communicate(timeout=240)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        raise
    return p.returncode, out, err


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("algo,sim_mode", [("sac", "ros"), ("td3", "in_process")])
def test_an_off_policy_session_trains_without_demonstrations(tmp_path, algo, sim_mode):
    code, out, err = run(tmp_path, "run", algo, 1500, f"sim_mode:={sim_mode}")
    assert code == 0, (out + err)[-3000:]
    assert "process[demo" not in out and "demonstrations:" not in out + err  # no demo_node, none asked
    result = (tmp_path / "run" / "result.txt").read_text()
    assert f"task inverted_pendulum, algorithm {algo}, seed 2, 1500 env steps, 6 iterations" in result
    assert "policy return" in result and "random policy return" in result
    r = rows(tmp_path / "run" / "progress.csv")
    assert [int(x["updates"]) for x in r] == [0, 1, 250, 250, 250, 250]  # from the 500th step, one per step
    assert [int(x["replay_size"]) for x in r] == [250, 500, 750, 1000, 1250, 1500]
    assert all(float(x["q1"]) != 0.0 for x in r[2:])
    assert (float(r[-1]["alpha"]) > 0) == (algo == "sac")
    assert "critic loss" in out  # the progress line's off-policy part


def test_a_resumed_session_continues_the_straight_rows_bit_for_bit(tmp_path):
    code, out, err = run(tmp_path, "straight", "td3", 1500, "sim_mode:=in_process")
    assert code == 0, (out + err)[-3000:]
    code, out, err = run(tmp_path, "resumed", "td3", 750, "sim_mode:=in_process")
    assert code == 0, (out + err)[-3000:]
    code, out, err = run(tmp_path, "resumed", "td3", 1500, "sim_mode:=in_process", "resume:=true")
    assert code == 0, (out + err)[-3000:]
    assert "resumed from" in out + err

    def numbers(name):
        return [{k: v for k, v in x.items() if k != "env_steps_per_sec"} for x in rows(tmp_path / name / "progress.csv")]
    assert numbers("resumed") == numbers("straight")


def test_a_bad_replay_setting_names_its_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("replay: {updates_per_step: 0}\n")
    port = free_port()
    p = subprocess.run([TRAIN, "-p", str(port), "task:=inverted_pendulum", "algo:=sac", "sim_mode:=in_process",
                        f"output_dir:={tmp_path / 'bad'}", f"params:={bad}"], capture_output=True, text=True,
                       env=ros_env(port, tmp_path / "ros_log"), timeout=120)
    assert "~replay/updates_per_step must be in [1, 1000], got 0 (int)" in p.stderr, p.stderr[-3000:]
    assert p.returncode == 2
