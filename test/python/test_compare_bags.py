"""compare_bags on bags written here with known values: the exact threshold accuracies, the
posture fractions, and its errors for bad input."""

import os
import subprocess
import sys

import pytest
import rosbag

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
TOOL = os.path.join(package_dir, "scripts", "compare_bags")
# catkin's run_tests environment may lack the devel space's messages (see test_live_plot).
devel = os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep)[0]
sys.path.insert(0, os.path.join(devel, "lib", "python3", "dist-packages"))
from gail_vr.msg import Transition  # noqa: E402

UPRIGHT, TILTED, UPSIDE_DOWN = (1, 0, 0, 0), (0.8, 0.6, 0, 0), (0, 1, 0, 0)  # up-axis z: 1, 0.28, -1


def write_bag(path, rows):
    """rows: (episode, observation, action, terminated) per step."""
    with rosbag.Bag(str(path), "w") as bag:
        for step, (episode, obs, act, terminated) in enumerate(rows):
            bag.write("/expert/transition", Transition(episode=episode, step=step, observation=list(obs),
                                                       action=list(act), terminated=terminated))


def run(*args):
    return subprocess.run([sys.executable, TOOL, *map(str, args)], capture_output=True, text=True, timeout=60)


@pytest.fixture
def bags(tmp_path):
    # obs[0]: the same values in both; obs[1..4]: a quaternion; obs[5]: apart; act[0]: half overlapping.
    expert = [(e, (k % 2, *UPRIGHT, k * 0.1), (k,), False) for e in range(2) for k in range(4)]
    other = [(0, (k % 2, *q, 2 + k * 0.1), (k + 2,), k == 3) for k, q in enumerate((UPRIGHT, TILTED, UPSIDE_DOWN, UPSIDE_DOWN))]
    write_bag(tmp_path / "expert.bag", expert)
    write_bag(tmp_path / "other.bag", other)
    return tmp_path


def test_accuracies_and_posture_are_exact(bags):
    r = run(bags / "expert.bag", bags / "other.bag", "--top", "8", "--up-quaternion", "1")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].endswith("8 expert steps")
    assert lines[1].endswith("4 steps, 1 episodes (length mean 4, min 4), 1 terminated")
    assert "upright / tilted / upside down: 0.25 / 0.25 / 0.50 (expert 1.00 / 0.00 / 0.00)" in lines[2]
    acc = {l.split()[0]: float(l.split()[2]) for l in lines[3:]}
    assert acc["obs[5]"] == 1.0     # every expert value below every other one
    assert acc["act[0]"] == 0.75    # expert 0 1 2 3 against 2 3 4 5: at t = 1, 1/2 against 0
    assert acc["obs[0]"] == 0.5     # the same 0 1 0 1: no threshold tells them apart
    assert acc["obs[1]"] == 0.875   # w: expert all 1, other 1 0.8 0 0: at t = 0.8, 0 against 3/4
    assert list(acc)[:2] == ["obs[5]", "obs[1]"]  # most telling first
    assert "expert     0.150 ±   0.112  this     2.150 ±   0.112" in lines[3]


def test_expert_episodes_keeps_the_first_ones(bags):
    r = run(bags / "expert.bag", bags / "other.bag", "--expert-episodes", "1")
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0].endswith("4 expert steps")


def test_bad_input_names_the_bag_and_exits_1(bags):
    write_bag(bags / "wide.bag", [(0, (0,) * 7, (0,), False)])
    write_bag(bags / "ragged.bag", [(0, (0,) * 6, (0,), False), (0, (0,) * 5, (0,), False)])
    write_bag(bags / "nan.bag", [(0, (0,) * 6, (0,), False), (0, (0,) * 6, (float("nan"),), False)])
    cases = [
        ((bags / "expert.bag", bags / "wide.bag"), "wide.bag: observation/action sizes 7/1, the expert's 6/1"),
        ((bags / "ragged.bag", bags / "other.bag"), "ragged.bag: its observations have 2 different sizes [5, 6]"),
        ((bags / "missing.bag", bags / "other.bag"), "missing.bag: not a readable bag"),
        ((bags / "expert.bag", bags / "nan.bag"), "nan.bag: episode 0 step 1 has a non-finite action"),
        ((bags / "expert.bag", bags / "other.bag", "--expert-episodes", "5"), None),
        ((bags / "expert.bag", bags / "other.bag", "--up-quaternion", "3"),
         "--up-quaternion 3: the observation has 6 entries, a quaternion needs 4 from there"),
    ]
    for args, message in cases:
        r = run(*args)
        if message is None:  # episodes beyond the bag's are fine: they are all used
            assert r.returncode == 0, r.stderr
            continue
        assert r.returncode == 1, args
        assert message in r.stderr, r.stderr
    write_bag(bags / "empty.bag", [])
    r = run(bags / "empty.bag", bags / "other.bag")
    assert r.returncode == 1 and "empty.bag: no /expert/transition messages" in r.stderr
