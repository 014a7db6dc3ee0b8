"""scripts/train (rosrun gail_vr train): train.launch exiting with the trainer's exit status, where
roslaunch exits 0 whatever the required trainer's code: 0 for a finished session, the trainer's
code for a bad parameter, non-zero for a session whose simulator node was lost; the study runner
reports a failed session's status."""

import os
import signal
import subprocess
import sys
import time
import xmlrpc.client

import pytest
import rosgraph

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study import runner, spec
from gail_vr_study.runner import free_port, ros_env

TRAIN = os.path.join(package_dir, "scripts", "train")
TINY = os.path.join(package_dir, "test", "trainer", "tiny.yaml")


def session(tmp_path, *args, params=TINY):
    """The wrapper's command for a tiny inverted_pendulum session on a master of its own, and its environment."""
    port = free_port()
    cmd = [TRAIN, "-p", str(port), "task:=inverted_pendulum", "algo:=gail", "seed:=1", "num_trajectories:=2",
           "num_envs:=2", "num_threads:=1", f"output_dir:={tmp_path / 'run'}", f"params:={params}", *args]
    return cmd, ros_env(port, tmp_path / "ros_log")


def run(cmd, env, timeout=120):
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, env=env,
                         text=True, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)  # roslaunch and its nodes too
        p.communicate()
        raise
    return p.returncode, out, err


def test_a_finished_session_exits_0(tmp_path):
    cmd, env = session(tmp_path, "sim_mode:=in_process", "total_env_steps:=256")
    code, out, err = run(cmd, env)
    assert code == 0, (out + err)[-3000:]
    assert "task inverted_pendulum, algorithm gail, seed 1" in (tmp_path / "run" / "result.txt").read_text()
    # roslaunch's red "REQUIRED process [trainer-N] has died!" block of a clean end is one plain line
    assert "REQUIRED process" not in err and "Initiating shutdown" not in err
    assert "train: the trainer node finished; roslaunch stops the session's other nodes" in err
    assert "train: the trainer node exited" not in err


def test_a_bad_parameter_exits_with_the_trainers_code(tmp_path):
    cmd, env = session(tmp_path, "sim_mode:=in_process", "total_env_steps:=256", "env_groups:=0")
    code, out, err = run(cmd, env)
    assert "/trainer: ~env_groups must be in [1, 4096], got 0 (int)" in err, (out + err)[-3000:]
    assert "process has died [pid" in err and "exit code 2," in err  # roslaunch's report, which it exits 0 after
    assert code == 2
    assert err.rstrip().endswith("train: the trainer node exited with code 2")
    assert not (tmp_path / "run" / "result.txt").exists()


def test_a_lost_simulator_exits_non_zero(tmp_path):
    params = tmp_path / "params.yaml"  # a lost step reply is given up after 2 s, not the default 10
    params.write_text(open(TINY).read() + "step_timeout: 2\n")
    cmd, env = session(tmp_path, "sim_mode:=ros", "total_env_steps:=10000000", params=params)
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, env=env,
                         text=True, start_new_session=True)
    try:
        progress = tmp_path / "run" / "progress.csv"
        deadline = time.monotonic() + 60
        while not (progress.exists() and len(progress.read_text().splitlines()) >= 2):  # a first iteration done
            assert p.poll() is None and time.monotonic() < deadline, "the session did not start iterating"
            time.sleep(0.2)
        master = rosgraph.Master("/test_train_wrapper", master_uri=env["ROS_MASTER_URI"])
        _, _, pid = xmlrpc.client.ServerProxy(master.lookupNode("/sim")).getPid("/test_train_wrapper")
        os.kill(pid, signal.SIGKILL)
        err = p.communicate(timeout=60)[1]
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
    assert p.returncode == 1, err[-3000:]
    # roslaunch sees the required sim_node die and stops the session, or the trainer sees the
    # simulator gone first and fails: either way a failure, not the 0 roslaunch exits with.
    assert ("train: the session ended without the trainer node's exit status (the required node sim died first)"
            in err or "train: the trainer node exited with code 1" in err), err[-3000:]
    assert not (tmp_path / "run" / "result.txt").exists()


def test_the_study_runner_reports_a_failed_sessions_status(tmp_path):
    run = spec.Run("s", "inverted_pendulum", "default", "gail", 1, 2, 256,
                   {"eval_episodes": 2, "num_steps": 64, "vr_lambda": -1}, 20, 2)
    with pytest.raises(RuntimeError) as e:
        runner.execute(run, str(tmp_path), 1)
    log = tmp_path / "s" / "inverted_pendulum" / "default" / "gail" / "1" / "train.log"
    assert str(e.value) == f"run inverted_pendulum/default/gail/1 failed: the session exited with status 2 (see {log})"
    assert "/trainer: ~vr_lambda must be a number in [0, 1e+06], got -1 (int)" in log.read_text()


def test_an_undeclared_launch_argument_is_refused_before_anything_starts(tmp_path):
    cmd, env = session(tmp_path, "sim_mode:=in_process", "total_env_step:=4096", "num_env:=2")
    code, out, err = run(cmd, env, timeout=30)
    assert code == 2, (out + err)[-3000:]
    assert "train: train.launch declares no argument 'total_env_step' (did you mean total_env_steps?)" in err
    assert "train: train.launch declares no argument 'num_env' (did you mean num_envs" in err
    assert "roslaunch" not in out and not (tmp_path / "run").exists()  # nothing was started


@pytest.mark.parametrize("launcher", [[TRAIN], ["roslaunch", "gail_vr", "train.launch"]], ids=["train", "roslaunch"])
def test_relative_paths_are_the_callers(tmp_path, launcher):
    import shutil
    shutil.copy(os.path.join(package_dir, "data", "demos", "inverted_pendulum.bag"), tmp_path / "demos.bag")
    shutil.copy(TINY, tmp_path / "tiny.yaml")
    port = free_port()
    cmd = launcher + ["-p", str(port), "task:=inverted_pendulum", "algo:=gail", "seed:=1", "num_trajectories:=2",
                      "num_envs:=2", "num_threads:=1", "total_env_steps:=256", "output_dir:=run", "params:=tiny.yaml",
                      "demos:=demos.bag"]
    # PWD as a shell in tmp_path sets it: the launch file reads relative paths from there.
    env = dict(ros_env(port, tmp_path / "ros_log"), PWD=str(tmp_path))
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path, env=env, timeout=120)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    assert (tmp_path / "run" / "result.txt").exists()  # output_dir:=run is the caller's ./run
    assert f"sources:       {tmp_path}/demos.bag" in p.stdout + p.stderr


def test_a_file_that_cannot_be_opened_is_named_with_the_path_tried(tmp_path):
    p = subprocess.run(["rosrun", "gail_vr", "evaluate_policy", "--policy", "nosuch.ck", "--episodes", "1"],
                       capture_output=True, text=True, cwd=tmp_path, timeout=60)
    assert p.returncode == 1, p.stdout + p.stderr  # a file that cannot be read (ARCHITECTURE.md, exit status)
    assert f"nosuch.ck: cannot open checkpoint (a relative path: tried {tmp_path}/nosuch.ck)" in p.stderr, p.stderr


def test_ctrl_c_stops_a_ros_mode_session_without_waiting_for_the_simulator(tmp_path):
    # A terminal's Ctrl-C reaches the whole process group: sim_node stops at once, and the
    # trainer, waiting for that step's reply, must see the shutdown then, not after
    # ~step_timeout (10 s here, the default), as it did.
    cmd, env = session(tmp_path, "sim_mode:=ros", "total_env_steps:=100000000")
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, env=env,
                         text=True, start_new_session=True)
    try:
        progress = tmp_path / "run" / "progress.csv"
        deadline = time.monotonic() + 60
        while not (progress.exists() and len(progress.read_text().splitlines()) >= 3):
            assert p.poll() is None and time.monotonic() < deadline, "the session did not start iterating"
            time.sleep(0.2)
        interrupted = time.monotonic()
        os.killpg(p.pid, signal.SIGINT)
        err = p.communicate(timeout=60)[1]
        took = time.monotonic() - interrupted
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
    assert "/trainer: shutdown at iteration" in err and "(resume with resume:=true)" in err, err[-3000:]
    assert (tmp_path / "run" / "checkpoint.ck").exists()
    # About 1.5 s on an idle 2-core machine (10.9 s before); the bound stays below the step
    # timeout the trainer used to wait out.
    assert took < 8, f"the session took {took:.1f} s to stop\n{err[-3000:]}"
