"""live_plot's command line: --help and unknown flags answer at once, no reachable master is an error
naming its URI after --master-timeout, and the ROS private parameters (_trainer:=) still work."""

import os
import subprocess
import sys
import time

import rosgraph

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env

LIVE_PLOT = os.path.join(package_dir, "scripts", "live_plot")


def headless(port, tmp_path):
    env = ros_env(port, tmp_path / "ros_log")
    env.pop("DISPLAY", None)
    env["MPLBACKEND"] = "Agg"
    return env


def live_plot(env, *args):
    # Before its arguments were parsed, live_plot ignored them and ran until killed (here: the timeout).
    return subprocess.run([LIVE_PLOT, *args], capture_output=True, text=True, stdin=subprocess.DEVNULL, env=env,
                          timeout=30)


def test_help_prints_the_usage_and_exits_0(tmp_path):
    r = live_plot(headless(free_port(), tmp_path), "--help")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("usage: live_plot [-h] [--master-timeout SECONDS]\n")
    assert "_trainer:=/trainer _save:=/tmp/live.png" in r.stdout and "(default 10)" in r.stdout


def test_an_unknown_flag_is_refused_with_exit_2(tmp_path):
    r = live_plot(headless(free_port(), tmp_path), "--no-such-flag")
    assert r.returncode == 2
    assert r.stderr.endswith("live_plot: error: unrecognized arguments: --no-such-flag\n")
    r = live_plot(headless(free_port(), tmp_path), "--master-timeout", "-1")
    assert (r.returncode, r.stderr.splitlines()[-1]) == (2, "live_plot: error: --master-timeout must be >= 0 "
                                                            "seconds, got -1.0")


def test_without_a_master_it_gives_up_naming_the_uri(tmp_path):
    port = free_port()  # nothing listens there
    start = time.monotonic()
    r = live_plot(headless(port, tmp_path), "_trainer:=/elsewhere", "--master-timeout", "1.5")
    seconds = time.monotonic() - start
    assert r.returncode == 1, r.stderr
    assert r.stderr == (f"live_plot: no ROS master at http://127.0.0.1:{port} after 1.5 s (ROS_MASTER_URI; start a "
                        "session or roscore first)\n")
    assert 1.5 <= seconds < 15


def test_with_a_master_it_subscribes_to_the_trainer_of_its_private_parameter(tmp_path):
    port = free_port()
    env = headless(port, tmp_path)
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    plot = None
    try:
        plot = subprocess.Popen([LIVE_PLOT, "_trainer:=/my_trainer", "--master-timeout", "20"], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, text=True)
        api = rosgraph.Master("/test_live_plot_args", master_uri=env["ROS_MASTER_URI"])
        subscribers = []
        for _ in range(150):
            assert plot.poll() is None, plot.communicate()[0]
            if api.is_online():
                subscribers = dict((t, n) for t, n in api.getSystemState()[1]).get("/my_trainer/stats", [])
                if subscribers:
                    break
            time.sleep(0.2)
        assert len(subscribers) == 1 and subscribers[0].startswith("/live_plot_"), subscribers
    finally:
        for p in (plot, master):
            if p is not None:
                p.terminate()
                try:
                    p.communicate(timeout=20)
                except subprocess.TimeoutExpired:  # a loaded machine: matplotlib's first draw can outlast it
                    p.kill()
                    p.communicate()
