#!/usr/bin/python3
"""A fake robot for test_controller.py: publishes joint states taken from a recorded bag (joints in
reverse order, so that the controller must match them by name), listens to the controller's
commands and diagnostics, and prints what it saw as JSON on its last line. One scenario per run:

  match COMMAND_FORMAT   each state of the bag's first episode, one at a time: the command computed
                         from it (joint_state: the one stamped with the state's stamp;
                         float64_multi_array: the 5th after the state was sent), and the
                         observation as the policy sees it
  timing                 states at 50 Hz for 3 s, then none for 0.5 s, then 50 Hz for 0.5 s: every
                         command's receive time and values, the last state's stamp before the pause,
                         and the diagnostics
  enable                 states at 100 Hz; ~enable false, true, false: the commands after each
  bad                    bad states between good ones (bad_states), every command
  closed_loop EPISODES   no fake robot: a sim_node in robot mode is the robot. Resets it EPISODES
                         times (reseeded with 1000 first, as evaluate_policy) and gives each
                         episode's joint positions, from the reset state on, for 200 steps
"""
import json
import math
import sys
import threading
import time

import rosbag
import rospy
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import SetBool

COMMAND = "/joint_group_effort_controller/command"


def bag_states(path, count=200):
    """The first `count` JointStates of a joint_state demonstration bag (200: its first episode), in
    the bag's order."""
    with rosbag.Bag(path) as bag:
        return [m for _, m, _ in bag.read_messages(topics=["/joint_states"])][:count]


def observation(state):
    return list(state.position) + list(state.velocity)


def reordered(state, stamp):
    """The state with its joints in reverse order, stamped `stamp`."""
    out = JointState()
    out.header.stamp = stamp
    out.name = list(reversed(state.name))
    out.position = list(reversed(state.position))
    out.velocity = list(reversed(state.velocity))
    return out


class Probe:
    def __init__(self, command_format):
        rospy.init_node("fake_robot", anonymous=True, disable_signals=True)
        self.lock = threading.Lock()
        self.commands = []  # (receive time, stamp or None, values)
        self.diagnostics = []
        msg_type = JointState if command_format == "joint_state" else Float64MultiArray
        rospy.Subscriber(COMMAND, msg_type, self.on_command, tcp_nodelay=True)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics)
        self.pub = rospy.Publisher("/joint_states", JointState, queue_size=100, tcp_nodelay=True)
        deadline = time.time() + 60
        while (not self.commands or self.pub.get_num_connections() == 0) and time.time() < deadline:
            time.sleep(0.01)
        assert self.commands, "no command within 60 s"

    def on_command(self, msg):
        stamp = msg.header.stamp.to_sec() if isinstance(msg, JointState) else None
        values = list(msg.effort) if isinstance(msg, JointState) else list(msg.data)
        with self.lock:
            self.commands.append((time.time(), stamp, values))

    def on_diagnostics(self, msg):
        for status in msg.status:
            if status.name.startswith("gail_vr controller"):
                with self.lock:
                    self.diagnostics.append({"message": status.message, **{v.key: v.value for v in status.values}})

    def count(self):
        with self.lock:
            return len(self.commands)

    def wait(self, predicate, timeout=5.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                if predicate(self.commands):
                    return True
            time.sleep(0.0005)
        return False

    def stream(self, states, seconds, rate=100.0):
        """Publishes the states cyclically at `rate` for `seconds`; the stamp of the last one."""
        t0, k, stamp = time.time(), 0, None
        while time.time() - t0 < seconds:
            stamp = rospy.Time.now()
            self.pub.publish(reordered(states[k % len(states)], stamp))
            k += 1
            time.sleep(max(0.0, t0 + k / rate - time.time()))
        return stamp.to_sec()


def match(probe, states, command_format):
    seen = []
    for state in states:
        stamp = rospy.Time.now()
        n = probe.count()
        probe.pub.publish(reordered(state, stamp))
        if command_format == "joint_state":
            ok = probe.wait(lambda c: any(s == stamp.to_sec() for _, s, _ in c[n:]))
            values = next(v for _, s, v in reversed(probe.commands) if s == stamp.to_sec()) if ok else None
        else:
            ok = probe.wait(lambda c: len(c) >= n + 5)
            values = probe.commands[n + 4][2] if ok else None
        seen.append({"observation": observation(state), "command": values})
    return {"states": seen}


def enable(probe, states):
    service = rospy.ServiceProxy("/controller/enable", SetBool)
    service.wait_for_service(30)
    phases = {}
    for name, on in (("start", None), ("off", False), ("on", True), ("off_again", False)):
        if on is not None:
            reply = service(on)
            assert reply.success, reply
        n = probe.count()
        probe.stream(states, 0.5)
        phases[name] = [v for _, _, v in probe.commands[n + 5:]]
    return phases


def bad_states(state):
    """(name, a function of the previous good stamp giving the state to send), for every bad kind."""
    def variant(change):
        def make(previous):
            msg = reordered(state, rospy.Time.now())
            change(msg, previous)
            return msg
        return make

    def without_elbow(msg, _):
        keep = [i for i, n in enumerate(msg.name) if n != "elbow"]
        msg.name, msg.position, msg.velocity = ([getattr(msg, f)[i] for i in keep] for f in ("name", "position", "velocity"))

    def set_value(field, joint, value):
        def change(msg, _):
            values = list(getattr(msg, field))
            values[msg.name.index(joint)] = value
            setattr(msg, field, values)
        return change

    def set_stamp(stamp):
        def change(msg, previous):
            msg.header.stamp = stamp(msg.header.stamp, previous)
        return change

    return [
        ("missing_joint", variant(without_elbow)),
        ("nan_position", variant(set_value("position", "shoulder", math.nan))),
        ("inf_velocity", variant(set_value("velocity", "finger_left", math.inf))),
        ("future_stamp", variant(set_stamp(lambda now, _: now + rospy.Duration(1.0)))),
        ("backwards_stamp", variant(set_stamp(lambda _, previous: previous - rospy.Duration(0.5)))),
        ("no_stamp", variant(set_stamp(lambda *_: rospy.Time(0)))),
        ("short_velocity", variant(lambda msg, _: setattr(msg, "velocity", [0.0]))),
        # Valid, but the policy's action saturates: clipped to the control range.
        ("huge_state", variant(lambda msg, _: setattr(msg, "position", [1e6] * len(msg.position)))),
    ]


def bad(probe, states):
    """Each bad state between 0.1 s streams of good ones."""
    previous = probe.stream(states, 0.3)
    for name, make in bad_states(states[0]):
        probe.pub.publish(make(rospy.Time.from_sec(previous)))
        time.sleep(0.05)
        previous = probe.stream(states, 0.1)
    probe.stream(states, 0.3)
    return {}


def closed_loop(episodes):
    from gail_vr.srv import Reset
    rospy.init_node("closed_loop_probe", anonymous=True, disable_signals=True)
    lock, received = threading.Lock(), []

    def on_state(msg):
        with lock:
            received.append(list(msg.position))

    rospy.Subscriber("/joint_states", JointState, on_state, tcp_nodelay=True)
    commands = []  # the controller's, until one comes from a state (not zero): the loop is closed
    rospy.Subscriber(COMMAND, Float64MultiArray, lambda msg: commands.append(any(msg.data)))
    deadline = time.time() + 60
    while not any(commands) and time.time() < deadline:
        time.sleep(0.01)
    assert any(commands), "no policy command within 60 s"
    time.sleep(1.0)  # and the simulator's own subscription to the commands connected (this one's may be first)
    rospy.wait_for_service("/sim/reset", 60)
    reset = rospy.ServiceProxy("/sim/reset", Reset)
    out = []
    for k in range(episodes):
        with lock:
            start = len(received)
        first = list(reset(reseed=(k == 0), seed=1000).batch.obs)
        deadline = time.time() + 60
        while time.time() < deadline:
            with lock:
                at = next((i for i in range(start, len(received)) if received[i] == first[:len(received[i])]), None)
                if at is not None and len(received) >= at + 200:
                    out.append(received[at:at + 200])
                    break
            time.sleep(0.01)
        assert len(out) == k + 1, f"episode {k}: 200 states after the reset not within 60 s"
    print(json.dumps({"episodes": out}))
    rospy.signal_shutdown("done")


def main():
    if sys.argv[1] == "closed_loop":
        return closed_loop(int(sys.argv[2]))
    scenario, bag, command_format = sys.argv[1], sys.argv[2], sys.argv[3]
    states = bag_states(bag)
    probe = Probe(command_format)
    if scenario == "match":
        result = match(probe, states, command_format)
    elif scenario == "timing":
        last = probe.stream(states, 3.0, rate=50)
        time.sleep(0.5)
        result = {"last_state": last, "resumed_at": time.time()}
        probe.stream(states, 0.5, rate=50)
    elif scenario == "enable":
        result = enable(probe, states)
    else:
        result = bad(probe, states)
    time.sleep(1.2)  # one more diagnostics report
    with probe.lock:
        result.update(commands=probe.commands, diagnostics=probe.diagnostics)
    print(json.dumps(result))
    rospy.signal_shutdown("done")


if __name__ == "__main__":
    main()
