"""The README's live inspection of a session works on this machine: `rostopic echo` of every topic the
session's nodes publish and `rosservice info` of every service they offer load their Python message
classes (the python3-*-msgs / -srvs packages scripts/setup.sh installs), and the safe services answer
a real `rosservice call`. A ros-mode session (sim_node with its rviz topics, demo_node, trainer)
runs until the checks are done and is then interrupted."""

import os
import re
import signal
import subprocess
import sys
import time
from xmlrpc.client import ServerProxy

import rosgraph

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env

TINY = os.path.join(package_dir, "test", "trainer", "tiny.yaml")
# train.launch as with rviz:=true (the simulator publishes tf, /joint_states, markers) without rviz.
LAUNCH = """<launch>
  <include file="$(find gail_vr)/launch/train.launch">
    <arg name="task" value="inverted_pendulum"/> <arg name="algo" value="gail"/> <arg name="seed" value="1"/>
    <arg name="sim_mode" value="ros"/> <arg name="num_trajectories" value="2"/> <arg name="num_envs" value="2"/>
    <arg name="num_threads" value="1"/> <arg name="total_env_steps" value="100000000"/>
    <arg name="output_dir" value="{out}"/> <arg name="params" value="{params}"/>
  </include>
  <param name="/sim/visualize" value="true"/>
</launch>
"""
CORE_TOPICS = {"/trainer/stats", "/trainer/d_loss", "/trainer/advantage_variance", "/trainer/rewards", "/diagnostics",
               "/tf", "/joint_states", "/sim/step", "/sim/action", "/sim/markers", "/demo/demonstrations",
               "/demo/summary", "/rosout", "/rosout_agg"}
# What a message of each topic must show (beyond arriving at all).
SHOWS = {"/trainer/stats": 'algorithm: "gail"', "/tf": "child_frame_id:", "/joint_states": "position:",
         "/trainer/d_loss": "data: ", "/sim/step": "num_envs: 2\n", "/diagnostics": "/trainer: training"}
SERVICE_TYPES = {"/trainer/save_checkpoint": "std_srvs/Trigger", "/sim/get_task_info": "gail_vr/GetTaskInfo",
                 "/sim/reset": "gail_vr/Reset", "/demo/get_demonstrations": "gail_vr/GetDemonstrations"}
NODE_SERVICE_TYPES = {"get_loggers": "roscpp/GetLoggers", "set_logger_level": "roscpp/SetLoggerLevel"}  # every node's
ROS_TOOLS = ("/rostopic_", "/rosservice_", "/test_live_inspection")


def start(cmd, env, log=subprocess.PIPE):
    # Unbuffered: a tool killed at the deadline still shows what it had printed.
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                            env={**env, "PYTHONUNBUFFERED": "1"}, text=True, start_new_session=True)


def finish(procs, timeout=120):
    """Each process's (exit code, output), all run at once. The bound is generous: some twenty
    Python tools start together beside a session that trains at full speed on two cores."""
    deadline = time.monotonic() + timeout
    results = {}
    for key, p in procs.items():
        try:
            out = p.communicate(timeout=max(0.1, deadline - time.monotonic()))[0]
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            out = p.communicate()[0] + "\n(timed out)"
        results[key] = (p.returncode, out)
    return results


def check_echo(topic, code, text):
    assert code == 0 and text.rstrip().endswith("---"), f"rostopic echo {topic}: exit {code}\n{text[-2000:]}"
    assert SHOWS.get(topic, "") in text, f"rostopic echo {topic}:\n{text[-2000:]}"


def check_calls(expected, env):
    """`rosservice call` of each service at once; its answer must hold the expected text."""
    answered = finish({s: start(["rosservice", "call", s], env) for s in expected})
    for service, (code, text) in answered.items():
        assert code == 0 and expected[service] in text, f"rosservice call {service}: exit {code}\n{text[-2000:]}"


def wait_for(condition, what, seconds, session=None, log=None):
    deadline = time.monotonic() + seconds
    while not condition():
        assert session is None or session.poll() is None, \
            f"the session ended: exit {session.returncode}\n{log.read_text()[-3000:]}"
        assert time.monotonic() < deadline, f"no {what} after {seconds} s"
        time.sleep(0.2)


def test_every_topic_and_service_of_a_session_answers(tmp_path):
    port = free_port()
    env = ros_env(port, tmp_path / "ros_log")
    out = tmp_path / "run"
    params = tmp_path / "params.yaml"  # interrupted mid-step, the trainer gives up on the reply after 2 s
    params.write_text(open(TINY).read() + "step_timeout: 2\n")
    launch = tmp_path / "session.launch"
    launch.write_text(LAUNCH.format(out=out, params=params))
    api = rosgraph.Master("/test_live_inspection", master_uri=env["ROS_MASTER_URI"])
    core = start(["roscore", "-p", str(port)], env)  # the master and the rosout node (/rosout_agg)
    early, session = {}, None

    def subscribed(topic):
        return api.is_online() and dict(api.getSystemState()[1]).get(topic)

    def relayed_to_an_echo():  # the rosout node's connection out on /rosout_agg (getBusInfo's rows)
        links = ServerProxy(api.lookupNode("/rosout")).getBusInfo("/test_live_inspection")[2]
        return any(link[2] == "o" and link[4] == "/rosout_agg" and link[5] for link in links)

    try:
        # The nodes log mostly at start, so /rosout and /rosout_agg are subscribed before they start;
        # rostopic echo waits for a topic's type, which /rosout has once the first echo (a node) runs.
        wait_for(lambda: subscribed("/rosout"), "rosout node", 30)
        early["/rosout_agg"] = start(["rostopic", "echo", "-n", "1", "/rosout_agg"], env)
        wait_for(lambda: len(subscribed("/rosout_agg") or []) == 1, "/rosout_agg subscriber", 30)
        # Registered is not yet connected: a line relayed before the echo's connection is lost.
        wait_for(relayed_to_an_echo, "connection from the rosout node to the /rosout_agg echo", 30)
        early["/rosout"] = start(["rostopic", "echo", "-n", "1", "/rosout"], env)
        wait_for(lambda: len(subscribed("/rosout") or []) == 2, "/rosout subscriber", 30)
        # To a file: a pipe nobody reads fills after some 400 progress lines and blocks the trainer.
        session_log = tmp_path / "session.log"
        with open(session_log, "w") as log:  # the session keeps its own copy of the descriptor
            session = start(["roslaunch", "-p", str(port), str(launch)], env, log)
        progress = out / "progress.csv"
        wait_for(lambda: progress.exists() and len(progress.read_text().splitlines()) >= 2, "iteration", 60, session,
                 session_log)

        publishers, _, services = api.getSystemState()
        nodes = {n for _, ns in publishers + services for n in ns if not n.startswith(ROS_TOOLS)}
        assert {"/sim", "/demo", "/trainer", "/rosout"} <= nodes
        topics = {t for t, ns in publishers if set(ns) & nodes}
        assert CORE_TOPICS <= topics, sorted(topics)
        served = {s for s, ns in services if set(ns) & nodes}
        assert set(SERVICE_TYPES) <= served, sorted(served)

        echo = {t: start(["rostopic", "echo", "-n", "1", t], env) for t in sorted(topics - set(early))}
        info = {s: start(["rosservice", "info", s], env) for s in sorted(served)}
        echoed = finish(echo)
        informed = finish(info)
        for topic, (code, text) in echoed.items():
            check_echo(topic, code, text)
        for service, (code, text) in informed.items():
            kind = SERVICE_TYPES.get(service) or NODE_SERVICE_TYPES.get(service.rsplit("/", 1)[1], "")
            assert code == 0 and f"Type: {kind}" in text and "Args:" in text, \
                f"rosservice info {service}: exit {code}\n{text}"

        # Real calls on the services that change nothing a session depends on. ~get_loggers first:
        # Debian's frees a node's loggers (get_loggers.h), and the trainer's log of the checkpoint
        # call is a new log statement, which would then crash it. Not the rosout node's: it is
        # roscore's own, with Debian's service.
        check_calls({f"{n}/get_loggers": 'name: "ros.gail_vr"' for n in sorted(nodes - {"/rosout"})}, env)
        check_calls({"/trainer/save_checkpoint": "success: True\nmessage: \"wrote " + str(out / "checkpoint.ck"),
                     "/sim/get_task_info": 'task: "inverted_pendulum"', "/demo/get_demonstrations": "ok: True"}, env)
        assert (out / "checkpoint.ck").exists()
        # The early echoes have a session node's line: a start-up one or the trainer's log of the
        # ~save_checkpoint call above, made after every connection to and from rosout was up.
        for topic, (code, text) in finish(early, timeout=60).items():
            check_echo(topic, code, text)
            assert re.search(r'^name: "/(sim|demo|trainer)"$', text, re.M), text
        assert session.poll() is None, f"the session ended: exit {session.returncode}\n{session_log.read_text()[-3000:]}"
    finally:
        if session is not None and session.poll() is None:
            session.send_signal(signal.SIGINT)  # roslaunch stops the session's nodes
            finish({"session": session}, timeout=30)
        finish(early, timeout=1)
        core.send_signal(signal.SIGINT)
        finish({"roscore": core}, timeout=20)
