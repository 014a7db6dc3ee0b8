"""controller_node (include/gail_vr/ros/controller_ros.h) against a fake robot that plays the joint
states of a recorded bag (controller_probe.py): its commands are the policy's actions to 1e-9, the
watchdog fires within 2 state periods, the rate holds at 500 Hz, ~enable gates it, bad states are
refused and named, and no command is ever non-finite or out of the control range. The policy is
a BC policy of test/urdf/gripper_arm.urdf trained here in a few seconds."""

import json
import re
import os
import signal
import subprocess
import time

import numpy as np
import pytest

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env
from controller_probe import bag_states  # the fake robot's own reading of the bag

ARM = os.path.join(package_dir, "test", "urdf", "gripper_arm.urdf")
PROBE = os.path.join(package_dir, "test", "python", "controller_probe.py")
LOW, HIGH = np.array([-8.0, -4.0, -5.0]), np.array([8.0, 4.0, 5.0])  # the URDF's efforts, elbow's default 4


def run(cmd, env, timeout=120):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                       text=True, timeout=timeout)
    return p.returncode, p.stdout


@pytest.fixture(scope="module")
def robot(tmp_path_factory):
    """A recorded arm bag (2 episodes), a BC policy trained on it, and a master."""
    tmp = tmp_path_factory.mktemp("controller")
    port = free_port()
    env = ros_env(port, tmp / "ros_log")
    bag = str(tmp / "arm.bag")
    code, out = run(["rosrun", "gail_vr", "record_demonstrations", "--task", "urdf", "--model", ARM,
                     "--default-effort", "4", "--pd-target", "1.0,-1.2,0.03", "--format", "joint_state",
                     "--episodes", "2", "--max-episode-steps", "200", "--output", bag], env)
    assert code == 0, out
    code, out = run(["rosrun", "gail_vr", "train", "-p", str(port), "task:=urdf", f"urdf:={ARM}",
                     "sim_params:=" + os.path.join(package_dir, "test", "urdf", "gripper_arm_sim.yaml"),
                     f"demos:={bag}", "demo_format:=joint_state", "subsample:=1", "algo:=bc",
                     "sim_mode:=in_process", "seed:=1", f"output_dir:={tmp / 'run'}"], env, timeout=300)
    policy = str(tmp / "run" / "checkpoint.ck")
    assert code == 0 and os.path.exists(policy), out[-3000:]
    # The master of the tests, after train's roslaunch (which ran one of its own) is gone.
    master = subprocess.Popen(["roscore", "-p", str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                              env=env, start_new_session=True)
    for _ in range(300):  # up before anything (a roslaunch would start a master of its own)
        if run(["rosparam", "get", "/run_id"], env, timeout=30)[0] == 0:
            break
        time.sleep(0.1)
    try:
        yield {"env": env, "bag": bag, "policy": policy, "tmp": tmp}
    finally:
        os.killpg(master.pid, signal.SIGINT)
        master.wait(timeout=30)


def expected_actions(robot, observations):
    """policy_node ~get_actions for the observations, clipped to the control range as evaluate_policy does."""
    env = robot["env"]
    server = subprocess.Popen(["rosrun", "gail_vr", "policy_node", "__name:=expert", "_serve:=true",
                               "_policy:=" + robot["policy"]], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                              env=env, start_new_session=True)
    try:
        script = ("import json, sys, rospy\nfrom gail_vr.srv import GetActions\n"
                  "rospy.wait_for_service('/expert/get_actions', 30)\n"
                  "obs = json.loads(sys.stdin.read())\n"
                  "r = rospy.ServiceProxy('/expert/get_actions', GetActions)(obs_dim=len(obs[0]), observations=sum(obs, []))\n"
                  "print(json.dumps([r.act_dim, list(r.actions)]))\n")
        p = subprocess.run(["python3", "-c", script], input=json.dumps(observations), stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, env=env, text=True, timeout=60)
        act_dim, actions = json.loads(p.stdout.strip().splitlines()[-1])
        assert act_dim == 3, p.stdout
    finally:
        os.killpg(server.pid, signal.SIGINT)
        server.wait(timeout=30)
    return np.clip(np.array(actions).reshape(len(observations), -1), LOW, HIGH)


def controller(robot, *params):
    """controller_node with these private parameters only (an earlier test's stay on the master)."""
    run(["rosparam", "delete", "/controller"], robot["env"], timeout=30)
    return subprocess.Popen(["rosrun", "gail_vr", "controller_node", "_policy:=" + robot["policy"], f"_model:={ARM}",
                             "_default_effort:=4", *params], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, env=robot["env"], text=True, start_new_session=True)


def probe(robot, scenario, command_format, *params):
    """The controller with params, the probe's scenario against it: (the probe's result, the controller's log)."""
    node = controller(robot, f"_command_format:={command_format}", *params)
    try:
        code, out = run(["python3", PROBE, scenario, robot["bag"], command_format], robot["env"], timeout=180)
    finally:
        os.killpg(node.pid, signal.SIGINT)
        log = node.communicate(timeout=30)[0]
    assert code == 0, out[-3000:] + log[-3000:]
    result = json.loads(out.strip().splitlines()[-1])
    commands = np.array([c[2] for c in result["commands"]])
    # Whatever the scenario: every command is finite and within the trained control range.
    assert commands.shape[1] == 3 and np.isfinite(commands).all(), log[-3000:]
    assert (commands >= LOW).all() and (commands <= HIGH).all(), log[-3000:]
    assert node.returncode == 0, log[-3000:]
    return result, log


@pytest.mark.parametrize("command_format", ["float64_multi_array", "joint_state"])
def test_commands_are_the_policys_actions_on_the_robots_states(robot, command_format):
    result, log = probe(robot, "match", command_format, "_start_enabled:=true", "_rate:=500", "_state_timeout:=5")
    seen = result["states"]
    assert len(seen) == 200 and all(s["command"] is not None for s in seen), log[-3000:]
    expected = expected_actions(robot, [s["observation"] for s in seen])
    got = np.array([s["command"] for s in seen])
    assert np.abs(got - expected).max() <= 1e-9, np.abs(got - expected).max()
    assert np.abs(expected).max() > 0.5  # a policy that acts, not zeros
    assert "joints shoulder, elbow, finger_left, finger_right" in log, log[-3000:]


def test_the_rate_holds_at_500_hz_the_watchdog_fires_within_two_state_periods_and_diagnostics_report(robot):
    # States at 50 Hz (20 ms); the watchdog at 1.5 state periods.
    result, log = probe(robot, "timing", "float64_multi_array", "_start_enabled:=true", "_rate:=500",
                        "_state_timeout:=0.03")
    times = np.array([c[0] for c in result["commands"]])
    values = np.array([c[2] for c in result["commands"]])
    steady = (times > times[0] + 1.0) & (times <= times[0] + 3.0)  # seconds 1-3 of the 3 s of states
    rate = (steady.sum() - 1) / (times[steady][-1] - times[steady][0])
    print(f"command rate {rate:.1f} Hz")
    assert abs(rate - 500) <= 25, rate
    # The first zero command after the states stopped, within 2 state periods of the last one.
    after = (times > result["last_state"]) & (np.abs(values).max(axis=1) == 0)
    first_zero = times[after][0] - result["last_state"]
    print(f"watchdog fired {1e3 * first_zero:.1f} ms after the last state")
    assert first_zero <= 0.040, first_zero
    assert "the newest state on /joint_states is" in log and "zero effort" in log, log[-3000:]
    # States again: policy commands again.
    resumed = (times > result["resumed_at"] + 0.1) & (np.abs(values).max(axis=1) > 0)
    assert resumed.sum() > 100, log[-3000:]
    assert "states again on /joint_states" in log, log[-3000:]
    diagnostics = [d for d in result["diagnostics"] if d["message"] == "policy"]
    assert diagnostics, result["diagnostics"]
    d = diagnostics[1] if len(diagnostics) > 1 else diagnostics[0]
    print("diagnostics:", d)
    assert abs(float(d["rate_hz"]) - 500) <= 25, d
    assert 0 < float(d["latency_mean_ms"]) <= float(d["latency_max_ms"]) < 50, d
    assert int(d["states_received"]) > 0 and d["enabled"] == "true", d
    assert any(int(x["watchdog_timeouts"]) >= 1 for x in result["diagnostics"]), result["diagnostics"]


def test_on_timeout_hold_repeats_the_last_policy_command(robot):
    result, log = probe(robot, "timing", "float64_multi_array", "_start_enabled:=true", "_rate:=500",
                        "_state_timeout:=0.03", "_on_timeout:=hold")
    times = np.array([c[0] for c in result["commands"]])
    values = np.array([c[2] for c in result["commands"]])
    pause = (times > result["last_state"] + 0.05) & (times < result["resumed_at"])
    assert pause.sum() > 100 and (np.abs(values[pause]).max(axis=1) > 0).all(), log[-3000:]
    assert (values[pause] == values[pause][0]).all()  # one command, held
    assert "holding the last command" in log, log[-3000:]


def test_enable_gates_the_policy(robot):
    result, log = probe(robot, "enable", "float64_multi_array", "_rate:=200")
    for phase in ("start", "off", "off_again"):
        assert result[phase] and np.abs(np.array(result[phase])).max() == 0, (phase, log[-3000:])
    assert np.abs(np.array(result["on"])).max(axis=1).min() > 0, log[-3000:]
    assert "disabled: zero effort until ~enable is called with true" in log, log[-3000:]


def test_bad_states_are_refused_with_their_reason_and_the_node_keeps_running(robot):
    result, log = probe(robot, "bad", "float64_multi_array", "_start_enabled:=true", "_rate:=200",
                        "_state_timeout:=5")
    for reason in ("joint elbow of the policy missing (the state has no other joints: a policy of another robot?)",
                   "joint shoulder has position nan", "joint finger_left has velocity inf", "s in the future",
                   "is not after the previous state's", "no header stamp",
                   "4 names but 4 positions and 1 velocities"):
        assert reason in log, (reason, log[-4000:])
    values = np.array([c[2] for c in result["commands"]])
    assert np.abs(values[-20:]).max() > 0  # still running the policy after them


def start_failure(robot, *params):
    """The controller's exit code and log when it refuses to start."""
    node = controller(robot, *params)
    try:
        log = node.communicate(timeout=60)[0]
    except subprocess.TimeoutExpired:
        os.killpg(node.pid, signal.SIGKILL)
        raise
    return node.returncode, log


def test_a_policy_of_another_robot_or_task_is_refused(robot, tmp_path):
    hopper = os.path.join(package_dir, "data", "experts", "hopper.ck")
    code, log = start_failure(robot, "_policy:=" + hopper)
    assert code == 2 and "was trained on task 'hopper'" in log, log
    # The arm without its elbow (a fixed joint): 3 joints, 2 motors.
    other = tmp_path / "arm_without_elbow.urdf"
    other.write_text(open(ARM).read().replace('<joint name="elbow" type="continuous">', '<joint name="elbow" type="fixed">'))
    code, log = start_failure(robot, f"_model:={other}")
    assert code == 2 and "policy has obs/act 8/3, task urdf has 6/2" in log, log


def test_a_command_topic_of_another_type_is_refused(robot):
    env = robot["env"]
    squatter = subprocess.Popen(["rostopic", "pub", "/joint_group_effort_controller/command", "std_msgs/String",
                                 "data: x"], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, env=env,
                                start_new_session=True)
    try:
        for _ in range(100):
            code, out = run(["rostopic", "type", "/joint_group_effort_controller/command"], env, timeout=30)
            if "std_msgs/String" in out:
                break
            time.sleep(0.1)
        code, log = start_failure(robot)
    finally:
        os.killpg(squatter.pid, signal.SIGINT)
        squatter.wait(timeout=30)
    assert code == 2, log
    assert "/joint_group_effort_controller/command is already advertised as std_msgs/String" in log, log


def test_the_simulator_as_the_robot_closes_the_loop_and_reproduces_the_tracking_figure(robot):
    """sim_node in robot mode (real time, at half speed) fed by the controller's commands, against the
    lock-step figure evaluate_policy gives for the same policy, seeds and reference episodes."""
    env = robot["env"]
    code, out = run(["rosrun", "gail_vr", "evaluate_policy", "--policy", robot["policy"], "--model", ARM,
                     "--default-effort", "4", "--episodes", "2", "--reference", robot["bag"], "--reference-format",
                     "joint_state"], env)
    assert code == 0, out
    lockstep, zero = (float(x) for x in
                      re.search(r"\(RMS position\) ([0-9.]+) .* zero torque ([0-9.]+)", out).groups())
    run(["rosparam", "delete", "/sim"], env, timeout=30)
    sim = subprocess.Popen(["rosrun", "gail_vr", "sim_node", "__name:=sim", "_task:=urdf", f"_model:={ARM}",
                            "_default_effort:=4", "_max_episode_steps:=400", "_real_time_factor:=0.5",
                            "_command_topic:=/joint_group_effort_controller/command"], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env, text=True,
                           start_new_session=True)
    node = controller(robot, "_start_enabled:=true", "_rate:=500", "_state_timeout:=0.5")
    try:
        code, out = run(["python3", PROBE, "closed_loop", "2"], env, timeout=180)
    finally:
        for p in (node, sim):
            os.killpg(p.pid, signal.SIGINT)
        logs = [p.communicate(timeout=30)[0] for p in (node, sim)]
    assert code == 0, out[-3000:] + "".join(log[-2000:] for log in logs)
    closed = np.array(json.loads(out.strip().splitlines()[-1])["episodes"])  # (2, 200, 4)
    reference = np.array([s.position for s in bag_states(robot["bag"], 400)]).reshape(2, 200, -1)
    error = float(np.sqrt(((closed - reference) ** 2).mean()))
    print(f"closed loop {error:.4f} rad, lock-step {lockstep:.4f} rad, zero torque {zero:.4f} rad")
    assert error < 0.08 and error / zero < 0.15, (error, lockstep, zero)
    assert abs(error - lockstep) < 0.003, (error, lockstep)
    assert "robot mode: task urdf, a step every 0.02 s" in logs[1], logs[1][-3000:]


def test_deploy_md_commands_run_the_policy_on_the_simulated_robot(robot):
    """docs/DEPLOY.md's controller commands as written there (the arm for robot.urdf): the arm
    goes where the demonstrations went, and /diagnostics reports the controller."""
    env, policy_dir = robot["env"], os.path.dirname(robot["policy"])
    run(["rosparam", "delete", "/sim"], env, timeout=30)
    run(["rosparam", "delete", "/controller"], env, timeout=30)
    port = env["ROS_MASTER_URI"].rsplit(":", 1)[1]
    launches = [subprocess.Popen(["roslaunch", "-p", port, "gail_vr", *args], stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=dict(env, PWD=policy_dir),
                                 text=True, cwd=policy_dir, start_new_session=True)
                for args in (["sim.launch", "task:=urdf", f"model:={ARM}", "sim_params:=" + os.path.join(
                                 package_dir, "test", "urdf", "gripper_arm_sim.yaml"),
                              "command_topic:=/joint_group_effort_controller/command"],
                             ["controller.launch", "policy:=checkpoint.ck", f"model:={ARM}", "default_effort:=4"])]
    try:
        for _ in range(120):
            code, out = run(["rosservice", "call", "/controller/enable", "data: true"], env, timeout=30)
            if code == 0:
                break
            time.sleep(0.5)
        assert code == 0 and "success: True" in out, out
        # 2.5 s of joint states: more than an episode (200 steps at dt 0.01 s, then a reset).
        code, states = run(["timeout", "2.5", "rostopic", "echo", "-p", "/joint_states"], env, timeout=30)
        lines = [line.split(",") for line in states.splitlines() if line.count(",") > 8]
        column = lines[0].index("field.position0")  # the shoulder's
        shoulder = [float(line[column]) for line in lines[1:]]
        assert len(shoulder) > 100 and max(shoulder) > 0.8, states[-2000:]  # to the demonstrations' 0.87 rad
        code, diag = run(["rostopic", "echo", "-n", "1", "/diagnostics"], env, timeout=30)
        assert code == 0 and 'message: "policy"' in diag and "latency_mean_ms" in diag, diag
    finally:
        for p in launches:
            os.killpg(p.pid, signal.SIGINT)
        logs = [p.communicate(timeout=60)[0] for p in launches]
    assert "robot mode: task urdf" in logs[0], logs[0][-3000:]
    assert "enabled: policy commands" in logs[1], logs[1][-3000:]
