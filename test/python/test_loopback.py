"""scripts/loopback.sh, which the README's commands source: the ROS graph listens on loopback only
(a master started with its environment refuses a connection to the host's network address)."""

import os
import socket
import subprocess
import sys
import time

import pytest

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port


def loopback_env():
    base = {k: v for k, v in os.environ.items() if k not in ("ROS_IP", "ROS_HOSTNAME", "ROS_MASTER_URI")}
    out = subprocess.run(["bash", "-c", f"source {package_dir}/scripts/loopback.sh && env"], env=base,
                         stdout=subprocess.PIPE, text=True, check=True).stdout
    return dict(line.split("=", 1) for line in out.splitlines() if "=" in line)


def host_address():
    """The address this host reaches the network from (no packet is sent), or None without a route."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        try:
            s.connect(("10.255.255.255", 1))
        except OSError:
            return None
        address = s.getsockname()[0]
    return None if address.startswith("127.") else address


def test_the_scripts_source_it_and_it_sets_loopback():
    for script in ("run_demo.sh", "test.sh"):
        assert 'source "$root/scripts/loopback.sh"' in open(os.path.join(package_dir, "scripts", script)).read()
    env = loopback_env()
    assert env["ROS_IP"] == "127.0.0.1"
    assert env["ROS_MASTER_URI"] == "http://127.0.0.1:11311"


def test_a_master_in_that_environment_is_not_reachable_from_the_network(tmp_path):
    address = host_address()
    if address is None:
        pytest.skip("this host has no network address to test against")
    port = free_port()
    env = dict(loopback_env(), ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_LOG_DIR=str(tmp_path))
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.1)
        else:
            raise AssertionError("the master never listened on 127.0.0.1")
        try:
            socket.create_connection((address, port), timeout=2).close()
            raise AssertionError(f"the master answers on {address}:{port}")
        except ConnectionRefusedError:
            pass
    finally:
        master.terminate()
        master.wait(timeout=10)
