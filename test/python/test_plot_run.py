"""scripts/plot_run.sh on a run whose true return has no value yet (no episode has ended), on one whose
algorithm does not report a figure (zero throughout), and on an off-policy run's columns."""
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
COLUMNS = ["iteration", "env_steps", "true_return", "d_loss", "advantage_variance", "policy_grad_norm",
           "reward_min", "reward_max", "hist_0", "hist_1"]


def write_progress(path, true_returns):
    with open(path, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for i, ret in enumerate(true_returns, start=1):
            f.write(f"{i},{2048 * i},{ret},{1.2 - 0.1 * i},{0.5 * i},{0.3 * i},-1,2,{10 * i},{5 * i}\n")


def pngs(d):
    return sorted(f for f in os.listdir(d) if f.endswith(".png") or ".tmp" in f or f.endswith(".dat"))


def test_a_column_without_a_finite_value_gives_no_figure_and_no_empty_file(tmp_path):
    write_progress(tmp_path / "progress.csv", ["nan", "nan"])
    (tmp_path / "return.png").write_bytes(b"")  # a stale empty figure of an earlier version
    p = subprocess.run(["bash", os.path.join(ROOT, "scripts/plot_run.sh"), str(tmp_path)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "no return.png" in p.stderr and "no value to plot" in p.stderr
    assert pngs(tmp_path) == ["advantage_variance.png", "d_loss.png", "policy_grad_norm.png",
                              "reward_distribution.png"]
    assert all(os.path.getsize(tmp_path / f) > 1000 for f in pngs(tmp_path))


def test_every_figure_once_the_return_has_values(tmp_path):
    write_progress(tmp_path / "progress.csv", ["nan", "12.5", "30"])
    p = subprocess.run(["bash", os.path.join(ROOT, "scripts/plot_run.sh"), str(tmp_path)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert pngs(tmp_path) == ["advantage_variance.png", "d_loss.png", "policy_grad_norm.png",
                              "return.png", "reward_distribution.png"]
    assert all(os.path.getsize(tmp_path / f) > 1000 for f in pngs(tmp_path))


def test_a_column_zero_throughout_gives_no_figure_and_off_policy_runs_get_theirs(tmp_path):
    columns = ["iteration", "env_steps", "true_return", "d_loss", "advantage_variance", "policy_grad_norm", "q1",
               "critic_loss", "reward_min", "reward_max", "hist_0", "hist_1"]
    with open(tmp_path / "progress.csv", "w") as f:  # a td3 run: no discriminator, no advantages, no PPO
        f.write(",".join(columns) + "\n")
        for i in range(1, 4):
            f.write(f"{i},{1000 * i},{10.0 * i},0,0,0,{2.5 * i},{0.5 / i},-1,2,{10 * i},{5 * i}\n")
    p = subprocess.run(["bash", os.path.join(ROOT, "scripts/plot_run.sh"), str(tmp_path)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "undefined" not in p.stderr  # gnuplot's "all points y value undefined!"
    assert pngs(tmp_path) == ["critic_loss.png", "q.png", "return.png", "reward_distribution.png"]
    assert all(os.path.getsize(tmp_path / f) > 1000 for f in pngs(tmp_path))
