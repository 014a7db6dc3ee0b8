"""sac, td3 and dac through train.launch (scripts/train): sac and td3 without demonstrations or a
demo_node, dac with them from a demo_node, in-process and through a sim_node, with the off-policy
statistics in progress.csv and the result's evaluation; resumed td3 and dac sessions continue the
straight session's rows bit for bit; a bad replay setting stops the trainer naming the key."""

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
# (The other algorithm's section would be refused: sac/ is sac's and dac's alone.)
SMALL = "num_steps: 250\nreplay: {{learning_starts: 500, batch_size: 64}}\n{algo}: {{hidden: [32, 32]}}\n"
SMALL_DAC = ("num_steps: 250\nreplay: {learning_starts: 500, batch_size: 64}\nsac: {hidden: [32, 32]}\n"
             "discriminator: {hidden: [16, 16]}\n")


def run(tmp_path, name, algo, steps, *args):
    params = tmp_path / "small.yaml"
    params.write_text(SMALL_DAC if algo == "dac" else SMALL.format(algo=algo))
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


@pytest.mark.parametrize("sim_mode", ["ros", "in_process"])
def test_a_dac_session_imitates_through_the_demo_node(tmp_path, sim_mode):
    code, out, err = run(tmp_path, "run", "dac", 1500, f"sim_mode:={sim_mode}", "num_trajectories:=4")
    assert code == 0, (out + err)[-3000:]
    assert "process[demo" in out  # the demonstrations come from a demo_node, as for the on-policy algorithms
    result = (tmp_path / "run" / "result.txt").read_text()
    assert "task inverted_pendulum, algorithm dac, seed 2, 1500 env steps, 6 iterations" in result
    r = rows(tmp_path / "run" / "progress.csv")
    assert [int(x["updates"]) for x in r] == [0, 1, 250, 250, 250, 250]
    # inverted_pendulum terminates: each terminated episode adds its absorbing loop to the buffer
    assert all(int(x["replay_size"]) > 250 * (i + 1) for i, x in enumerate(r))
    assert all(float(x["d_loss"]) > 0 and 0 <= float(x["disc_expert_accuracy"]) <= 1 for x in r[1:])
    assert all(float(x["advantage_variance"]) > 0 for x in r[1:])
    assert float(r[-1]["reward_std"]) > 0  # the discriminator's rewards of the last batch, not the env's 1s
    assert "d_loss" in out  # the progress line's adversarial off-policy part


@pytest.mark.parametrize("algo", ["td3", "dac"])
def test_a_resumed_session_continues_the_straight_rows_bit_for_bit(tmp_path, algo):
    code, out, err = run(tmp_path, "straight", algo, 1500, "sim_mode:=in_process")
    assert code == 0, (out + err)[-3000:]
    code, out, err = run(tmp_path, "resumed", algo, 750, "sim_mode:=in_process")
    assert code == 0, (out + err)[-3000:]
    code, out, err = run(tmp_path, "resumed", algo, 1500, "sim_mode:=in_process", "resume:=true")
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
