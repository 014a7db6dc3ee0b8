"""docs/OWN_ROBOT.md, command by command, on test/urdf/gripper_arm.urdf (package:// STL meshes,
a fixed joint, a joint without an effort limit, a mimic joint): record a robot's /joint_states
bag from a scripted controller, inspect it, look at the simulator's layout and its robot at
rest, train with train.launch, and measure how well the policy tracks the demonstrations."""

import concurrent.futures
import os
import re
import signal
import subprocess
import sys
import time

import yaml

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env

ARM = os.path.join(package_dir, "test", "urdf", "gripper_arm.urdf")
SIM_PARAMS = os.path.join(package_dir, "test", "urdf", "gripper_arm_sim.yaml")


def run(cmd, env, timeout=120):
    """Exit code and output of cmd; on a timeout its whole process group (a roslaunch's nodes too)
    is killed before the error is raised."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                         text=True, start_new_session=True)
    try:
        out = p.communicate(timeout=timeout)[0]
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        raise
    return p.returncode, out


def record(env, bag, episodes):
    """A PD controller on the simulated robot, recorded as a robot would be (joint_state)."""
    return run(["rosrun", "gail_vr", "record_demonstrations", "--task", "urdf", "--model", ARM, "--default-effort", "4",
                "--pd-target", "1.0,-1.2,0.03", "--format", "joint_state", "--episodes", str(episodes),
                "--max-episode-steps", "200", "--output", bag], env)


def test_a_urdf_robot_from_joint_states_to_a_tracking_policy(tmp_path):
    port = free_port()
    env = ros_env(port, tmp_path / "ros_log")
    bag = str(tmp_path / "arm.bag")

    # 1. The demonstrations.
    code, out = record(env, bag, 10)
    assert code == 0, out
    assert "wrote " + bag + " (2000 steps, joint_state" in out, out

    # 2. What the bag holds.
    code, out = run(["rosrun", "gail_vr", "inspect_demonstrations", "--format", "joint_state", "--bag", bag], env)
    assert code == 0, out
    assert re.search(r"trajectories:\s+10 ", out) and re.search(r"obs_dim:\s+8\n", out), out
    assert re.search(r"act_dim:\s+3\n", out), out

    # 3. The simulator: its observation/action layout, and the robot at rest on /joint_states;
    #    with a gentler gripper than the URDF's 5 N.
    sim_params = tmp_path / "sim.yaml"
    sim_params.write_text(open(SIM_PARAMS).read() + "actuators:\n  finger_left: {ctrl_range: [-1, 1]}\n")
    sim = subprocess.Popen(["roslaunch", "-p", str(port), "gail_vr", "sim.launch", "task:=urdf", f"model:={ARM}",
                            f"sim_params:={sim_params}"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           stdin=subprocess.DEVNULL, env=env, text=True, start_new_session=True)
    try:
        info = ""
        for _ in range(60):
            code, info = run(["rosservice", "call", "/sim/get_task_info"], env, timeout=30)
            if code == 0:
                break
            time.sleep(0.5)
        assert code == 0, info
        info = yaml.safe_load(info)
        joints = ["shoulder", "elbow", "finger_left", "finger_right"]
        assert info["observation_names"] == [j + "/position" for j in joints] + [j + "/velocity" for j in joints]
        assert info["actuator_names"] == joints[:3]
        assert info["action_high"] == [8.0, 4.0, 1.0]  # URDF effort, ~default_effort, ~actuators
        assert info["max_episode_steps"] == 200
        assert info["can_terminate"] is False  # a robot's episodes end at the time limit only
        code, state = run(["rostopic", "echo", "-n", "1", "/joint_states"], env, timeout=30)
        assert code == 0, state
        assert yaml.safe_load(state.split("---")[0])["name"] == joints, state
    finally:
        os.killpg(sim.pid, signal.SIGINT)
        log = sim.communicate(timeout=30)[0]
    assert "joint 'elbow' has no effort limit: using the default effort 4" in log, log[-3000:]

    # 4. Training on the bag through the three nodes.
    run_dir = tmp_path / "run"
    code, log = run(["roslaunch", "-p", str(port), "gail_vr", "train.launch", "task:=urdf", f"urdf:={ARM}",
                     f"sim_params:={SIM_PARAMS}", f"demos:={bag}", "demo_format:=joint_state", "subsample:=1",
                     "seed:=1", f"output_dir:={run_dir}"], env, timeout=600)
    result = (run_dir / "result.txt").read_text() if (run_dir / "result.txt").exists() else ""
    assert "task urdf, algorithm gail_vr, seed 1" in result, log[-3000:]
    assert "demonstrations: 10 trajectories, 2000 pairs" in log, log[-3000:]

    # 5. How well the policy's joint trajectories follow the demonstrations'.
    code, out = run(["rosrun", "gail_vr", "evaluate_policy", "--policy", str(run_dir / "checkpoint.ck"), "--model",
                     ARM, "--default-effort", "4", "--reference", bag, "--reference-format", "joint_state"], env)
    assert code == 0, out
    m = re.search(r"joint tracking error \(RMS position\) ([0-9.]+) .* zero torque ([0-9.]+); ratio ([0-9.]+)", out)
    assert m, out
    print(out)
    error, zero, ratio = (float(g) for g in m.groups())
    assert zero > 0.5, out  # the reach is large: left alone the arm hangs far from the demonstrations
    assert error < 0.08 and ratio < 0.15, out


def dataset(env, service):
    """The dataset a demo_node serves, once it is ready (None if it is not within a minute)."""
    for _ in range(120):
        code, out = run(["rosservice", "call", service], env, timeout=30)
        if code == 0:
            reply = yaml.safe_load(out)
            if reply["ok"]:
                return reply["dataset"]
        time.sleep(0.25)
    return None


def test_a_robot_bag_played_live_trains_on_the_file_modes_demonstrations(tmp_path):
    port = free_port()
    env = ros_env(port, tmp_path / "ros_log")
    bag = str(tmp_path / "arm.bag")
    code, out = record(env, bag, 2)
    assert code == 0, out
    # States and commands are paired by arrival time: at a quarter of real time the steps are
    # 40 ms apart, far more than twice the tolerance, which is far more than the jitter.
    run_dir = tmp_path / "run"
    session = subprocess.Popen(
        ["roslaunch", "-p", str(port), "gail_vr", "train.launch", "task:=urdf", f"urdf:={ARM}",
         f"sim_params:={SIM_PARAMS}", f"demos:={bag}", "demo_format:=joint_state", "demo_mode:=live",
         "play_rate:=0.25", "pair_tolerance:=0.012", "num_trajectories:=2", "subsample:=1", "seed:=1",
         # Long enough for the polls below to reach the live demo_node before the session, and its
         # master, end (a rosservice call of the dataset takes about a second; the session trains at
         # ~30k env steps/s once the dataset is served).
         "total_env_steps:=65536", f"params:={os.path.join(package_dir, 'test', 'trainer', 'tiny.yaml')}",
         f"output_dir:={run_dir}"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
        env=env, text=True, start_new_session=True)
    try:
        # The same bag read by a file-mode demo_node beside the session's live one (the session, and
        # its master, end soon after the live one serves).
        file_node = subprocess.Popen(["rosrun", "gail_vr", "demo_node", "__name:=file_demo", f"_bags:={bag}",
                                      "_format:=joint_state", "_num_trajectories:=2", "_subsample:=1", "_seed:=1",
                                      "_task:=urdf"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, env=env, text=True, start_new_session=True)
        try:  # both polled at once: the live one from the session's start, not after the file one
            with concurrent.futures.ThreadPoolExecutor(2) as pool:
                polls = [pool.submit(dataset, env, s) for s in ("/file_demo/get_demonstrations",
                                                                 "/demo/get_demonstrations")]
                from_file, live = (p.result() for p in polls)
        finally:
            os.killpg(file_node.pid, signal.SIGINT)
            file_node.communicate(timeout=30)
        log = session.communicate(timeout=300)[0]
    finally:
        if session.poll() is None:
            os.killpg(session.pid, signal.SIGINT)
            session.communicate(timeout=30)
    assert live is not None, "the live demo_node never served: " + log[-3000:]
    assert from_file is not None
    assert live["trajectory_lengths"] == from_file["trajectory_lengths"] == [200, 200]
    assert live["observations"] == from_file["observations"]  # pair for pair, bit for bit
    assert live["actions"] == from_file["actions"]
    assert "demonstrations: 2 trajectories, 400 pairs" in log, log[-3000:]
    result = (run_dir / "result.txt").read_text() if (run_dir / "result.txt").exists() else ""
    assert "task urdf, algorithm gail_vr, seed 1" in result, log[-3000:]


def test_a_urdf_robot_trains_in_process_as_through_the_nodes(tmp_path):
    """task:=urdf with sim_mode:=in_process: the trainer's own MuJoCo takes the URDF and the simulator
    settings (sim_params) that the sim_node takes otherwise, and the two sessions' numbers are the same."""
    port = free_port()
    env = ros_env(port, tmp_path / "ros_log")
    bag = str(tmp_path / "arm.bag")
    code, out = record(env, bag, 2)
    assert code == 0, out
    rows = {}
    for mode in ("ros", "in_process"):
        run_dir = tmp_path / mode
        code, log = run(["roslaunch", "-p", str(port), "gail_vr", "train.launch", "task:=urdf", f"urdf:={ARM}",
                         f"sim_params:={SIM_PARAMS}", f"demos:={bag}", "demo_format:=joint_state", "subsample:=1",
                         "seed:=1", "total_env_steps:=4096", f"sim_mode:={mode}", f"output_dir:={run_dir}"], env,
                        timeout=300)
        assert (run_dir / "result.txt").exists(), log[-3000:]
        with open(run_dir / "progress.csv") as f:
            header, *lines = [line.rstrip("\n").split(",") for line in f]
        wall = header.index("env_steps_per_sec")
        rows[mode] = [[v for i, v in enumerate(line) if i != wall] for line in lines]
    assert len(rows["ros"]) == 2 and rows["in_process"] == rows["ros"]
