"""The install spaces of `catkin_make install` and of `catkin_make_isolated --install` (scripts/test.sh
makes both before the tests, the second in the workspace build/.ws_isolated): each copied
away and used with the checkout hidden under an empty tmpfs in a mount namespace of its own (so
neither the source tree nor its devel space can be read), a training session runs through
train.launch with its three nodes, evaluate_policy scores its checkpoint on the installed models,
and the study runner expands an installed study file."""

import glob
import os
import shutil
import subprocess
import warnings

import pytest

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port

# test/trainer/tiny.yaml's sizes (the checkout is hidden from the session, so a copy is written).
TINY = ("num_steps: 64\npolicy_hidden: [16, 16]\nvalue_hidden: [16, 16]\nppo: {epochs: 2, minibatches: 4}\n"
        "discriminator: {hidden: [16, 16]}\ndisc_minibatches: 2\neval_episodes: 2\nconnect_timeout: 30\n")


def install_space(kind):
    """build/.ws/install (catkin_make install) or build/.ws_isolated/install_isolated."""
    devel = os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep)[0]
    ws = os.path.dirname(devel)
    install = os.path.join(ws, "install") if kind == "catkin_make" else os.path.join(ws + "_isolated",
                                                                                    "install_isolated")
    if not os.path.isfile(os.path.join(install, "setup.bash")):
        pytest.fail(f"no install space at {install}: scripts/test.sh makes it ({kind})")
    return install


@pytest.mark.parametrize("kind", ["catkin_make", "catkin_make_isolated"])
def test_a_session_runs_from_the_install_space_with_the_checkout_hidden(tmp_path, kind):
    prefix = tmp_path / "opt" / "gail_vr"
    shutil.copytree(install_space(kind), prefix, symlinks=True)
    (tmp_path / "tiny.yaml").write_text(TINY)
    port = free_port()
    run = tmp_path / "run"
    # Without the privilege to make a mount namespace (a restricted container) the checkout stays
    # visible, and the assertions below on the paths used are what remains of the check.
    isolate = ["unshare", "--mount", "--propagation", "private"]
    hidden = subprocess.run(isolate + ["true"], capture_output=True).returncode == 0
    if not hidden:
        warnings.warn("unshare --mount is not permitted here: the checkout is not hidden from the session")
    hide = f'mount -t tmpfs hidden {package_dir}\ntest -z "$(ls -A {package_dir})"\n' if hidden else ""
    script = f"""set -e
{hide}source {prefix}/setup.bash
echo "package: $(rospack find gail_vr)"
rosrun gail_vr train -p {port} task:=inverted_pendulum algo:=gail seed:=1 num_envs:=2 num_threads:=1 \
    total_env_steps:=1024 num_trajectories:=2 output_dir:={run} params:={tmp_path / 'tiny.yaml'}
rosrun gail_vr evaluate_policy --policy {run}/checkpoint.ck --episodes 2 --baselines 0
rosrun gail_vr study {prefix}/share/gail_vr/config/studies/small.yaml --root {tmp_path / 'studies'} --print-commands
"""
    env = {"HOME": str(tmp_path), "PATH": "/usr/bin:/bin", "ROS_MASTER_URI": f"http://127.0.0.1:{port}",
           "ROS_IP": "127.0.0.1", "ROS_HOSTNAME": "127.0.0.1", "ROS_LOG_DIR": str(tmp_path / "ros_log")}
    r = subprocess.run((isolate if hidden else []) + ["bash", "-c", script], env=env,
                       capture_output=True, text=True, timeout=300, stdin=subprocess.DEVNULL)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-4000:]
    assert f"package: {prefix}/share/gail_vr\n" in r.stdout, out[-4000:]
    result = (run / "result.txt").read_text()
    assert "task inverted_pendulum, algorithm gail, seed 1, 1024 env steps" in result, result
    assert "process[sim-" in out and "process[demo-" in out and "process[trainer-" in out, out[-4000:]
    sim_log = "".join(open(p).read() for p in glob.glob(str(tmp_path / "ros_log" / "*" / "sim-*-stdout.log")))
    assert f"model {prefix}/share/gail_vr/models/inverted_pendulum.xml;" in sim_log, sim_log  # the installed model
    assert "policy return" in r.stdout and "inverted_pendulum" in r.stdout, out[-4000:]
    commands = [l for l in r.stdout.splitlines() if f"{prefix}/share/gail_vr/scripts/study" in l]
    assert len(commands) > 0, out[-4000:]
