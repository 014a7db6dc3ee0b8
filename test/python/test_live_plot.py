"""live_plot under Xvfb against a short session, gail's and dac's: a screenshot of its window (xwd)
has curves drawn in every axes (non-background pixels inside each axes box the tool reports), and
an off-policy session's fourth curve is its critics' loss."""

import os
import struct
import subprocess
import sys
import time

import numpy as np
import pytest

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study.runner import free_port, ros_env


def read_xwd(path):
    """RGB pixels (height x width x 3) of a 24/32-bit TrueColor XWD file."""
    data = open(path, "rb").read()
    h = struct.unpack(">25I", data[:100])
    header_size, width, height, byte_order, bpp, bytes_per_line, ncolors = h[0], h[4], h[5], h[7], h[11], h[12], h[19]
    assert bpp == 32, f"bits per pixel {bpp}"
    start = header_size + 12 * ncolors
    raw = np.frombuffer(data[start:start + height * bytes_per_line], dtype=np.uint8).reshape(height, bytes_per_line)
    px = raw[:, :4 * width].reshape(height, width, 4)
    return px[:, :, [2, 1, 0]] if byte_order == 0 else px[:, :, [1, 2, 3]]  # LSBFirst: B G R x


# dac: small networks, updates from the 500th of 2000 env steps (250 per iteration).
SMALL_DAC = ("num_steps: 250\nreplay: {learning_starts: 500, batch_size: 64}\nsac: {hidden: [32, 32]}\n"
             "discriminator: {hidden: [16, 16]}\n")


@pytest.mark.parametrize("algo", ["gail", "dac"])
def test_live_plot_draws_every_curve_under_xvfb(tmp_path, algo):
    port, display = free_port(), f":{90 + free_port() % 100}"
    env = dict(ros_env(port, tmp_path / "ros_log"), DISPLAY=display)
    # catkin's run_tests environment caches the PYTHONPATH of the first configure, which on a
    # fresh machine lacks the devel space's messages that live_plot imports.
    devel = env.get("CMAKE_PREFIX_PATH", "").split(os.pathsep)[0]
    env["PYTHONPATH"] = os.pathsep.join(p for p in [os.path.join(devel, "lib", "python3", "dist-packages"),
                                                    env.get("PYTHONPATH", "")] if p)
    procs = []
    try:
        procs.append(subprocess.Popen(["Xvfb", display, "-screen", "0", "1400x900x24", "-nolisten", "tcp"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        procs.append(subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        time.sleep(2)
        plot_log = open(tmp_path / "live_plot.log", "w+")
        procs.append(subprocess.Popen(["rosrun", "gail_vr", "live_plot", f"_save:={tmp_path / 'live.png'}"],
                                      env=env, stdout=plot_log, stderr=subprocess.STDOUT))
        time.sleep(3)  # subscribed before the session's first statistics
        if algo == "dac":
            params = tmp_path / "small_dac.yaml"
            params.write_text(SMALL_DAC)
            sizes = ["num_envs:=1", "total_env_steps:=2000"]
        else:
            params = os.path.join(package_dir, "test", "trainer", "tiny.yaml")
            sizes = ["num_envs:=2", "total_env_steps:=8192"]
        session = subprocess.run(
            ["roslaunch", "-p", str(port), "gail_vr", "train.launch", "task:=inverted_pendulum", f"algo:={algo}",
             "seed:=1", "sim_mode:=in_process", "num_threads:=1", *sizes, f"output_dir:={tmp_path / 'run'}",
             f"params:={params}"],
            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, timeout=240, text=True)
        assert (tmp_path / "run" / "result.txt").exists(), session.stdout[-3000:]
        boxes = {}
        for _ in range(40):  # the tool prints its axes once it has drawn data
            plot_log.seek(0)
            boxes = {l.split()[1].rstrip(":"): [int(v) for v in l.split()[2:6]]
                     for l in plot_log.read().splitlines() if l.startswith("axes ")}
            if len(boxes) == 5:
                break
            time.sleep(0.5)
        plot_log.seek(0)
        assert len(boxes) == 5, plot_log.read()
        fourth = "critic_loss" if algo == "dac" else "policy_grad_norm"
        assert set(boxes) == {"true_return", "d_loss", "advantage_variance", fourth, "histogram"}, boxes
        time.sleep(1.5)  # a redraw with every iteration
        shot = tmp_path / "window.xwd"
        subprocess.run(["xwd", "-display", display, "-name", "gail_vr live plot", "-silent", "-out", str(shot)],
                       check=True, timeout=30)
        px = read_xwd(str(shot))
        for name, (x0, y0, x1, y1) in boxes.items():
            inside = px[y0 + 4:y1 - 4, x0 + 4:x1 - 4].astype(int)
            drawn = int(np.count_nonzero(np.abs(inside - 255).sum(axis=2) > 60))
            assert drawn > 30, f"axes {name} {boxes[name]}: {drawn} drawn pixels in the screenshot"
        assert (tmp_path / "live.png").stat().st_size > 10000
    finally:
        for p in reversed(procs):
            p.terminate()
            p.wait(timeout=10)
