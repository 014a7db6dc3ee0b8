"""The study runner: its statistics on fixed numbers, the study file's errors, and a tiny real study
(inverted_pendulum, 2 algorithms x 2 seeds, train.launch in-process) run, resumed and aggregated,
also with a run known only from an earlier aggregate's runs.csv."""

import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

import numpy as np
import pytest

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study import aggregate, figures, runner, spec, stats

STUDY = os.path.join(package_dir, "scripts", "study")
TINY = os.path.join(package_dir, "test", "python", "tiny_study.yaml")


def test_iqm_cuts_a_quarter_from_each_end():
    assert stats.iqm(np.arange(1, 9)) == 4.5            # mean of 3, 4, 5, 6
    assert stats.iqm([100, 1, 10, 2, 3]) == 5.0         # sorted 1 2 3 10 100: mean of 2, 3, 10
    assert stats.iqm([1.0, 2.0, 3.0]) == 2.0            # fewer than 4: the plain mean
    assert math.isnan(stats.iqm([]))


def test_bootstrap_ci_is_seeded_and_stratified():
    x = [[0.1, 0.5, 0.9, 0.3, 0.7, 0.2, 0.8, 0.4, 0.6, 1.0]]
    a = stats.stratified_bootstrap_ci(x, seed=3)
    assert a == stats.stratified_bootstrap_ci(x, seed=3)
    assert a != stats.stratified_bootstrap_ci(x, seed=4)
    assert 0.1 < a[0] < stats.iqm(x[0]) < a[1] < 1.0
    # Two values: a resample's mean is 0, 0.5 or 1; the 2.5% and 97.5% quantiles are the ends.
    assert stats.stratified_bootstrap_ci([[0.0, 1.0]], statistic=np.mean) == (0.0, 1.0)
    # Stratified: each task keeps its own count, so constant tasks give a point interval...
    assert stats.stratified_bootstrap_ci([[0.0, 0.0], [1.0, 1.0]], statistic=np.mean) == (0.5, 0.5)
    # ...where pooling them would not.
    assert stats.stratified_bootstrap_ci([[0.0, 0.0, 1.0, 1.0]], statistic=np.mean) != (0.5, 0.5)


def test_steps_to_threshold_and_late_drop_on_a_synthetic_curve():
    steps = [2048, 4096, 6144, 8192, 10240]
    curve = [math.nan, 0.5, 0.95, 1.1, 0.8]
    assert stats.steps_to_threshold(steps, curve, 0.9) == 6144
    assert stats.steps_to_threshold(steps, curve, 1.2) is None
    assert stats.late_drop(curve, window=1) == pytest.approx(0.3)
    # Averaged over 2 rows: 0.5 0.725 1.025 0.95 -> best 1.025, final 0.95.
    assert stats.late_drop(curve, window=2) == pytest.approx(0.075)
    assert stats.late_drop([0.2, 0.4]) == 0.0
    np.testing.assert_allclose(stats.normalize([10.0, 55.0], 10.0, 100.0), [0.0, 0.5])


def test_curve_points_are_log_spaced_iterations_with_the_first_and_the_last():
    steps = np.arange(1, 501) * 1000.0
    idx = aggregate.curve_indices(steps)
    assert idx[0] == 0 and idx[-1] == 499 and np.all(np.diff(idx) > 0) and len(idx) <= aggregate.CURVE_POINTS
    assert np.sum(steps[idx] <= 10000) >= 10  # log-spaced: a fifth of the points in the run's first 2%
    assert list(aggregate.curve_indices(np.array([2048.0, 4096.0]))) == [0, 1]


def test_offpolicy_diagnostics_are_drawn_for_runs_with_a_discriminator_and_a_critic_only(tmp_path):
    steps = np.arange(1, 6) * 1000.0

    def result(algo, variant, d_loss, critic_loss, seed=1, at=steps):
        run = type("Run", (), {"task": "hopper", "variant": variant, "algo": algo, "seed": seed})
        n = len(at)
        diagnostics = {"d_loss": np.full(n, d_loss), "critic_loss": np.full(n, critic_loss),
                       "disc_policy_accuracy": np.full(n, 0.9), "advantage_variance": np.full(n, 10.0)}
        diagnostics["d_loss"][0] = diagnostics["critic_loss"][0] = 0.0  # before learning_starts
        return type("Result", (), {"run": run, "diagnostics": diagnostics, "steps": at})

    dac, dac_vr = result("dac", "default", 0.5, 8.0), result("dac", "vr", 0.4, 6.0)
    gail, sac = result("gail", "default", 1.2, 0.0), result("sac", "default", 0.0, 3.0)
    recorded = result("dac", "default", 0.3, 4.0, seed=2, at=steps[[0, 2, 4]])  # from a curves.csv: some iterations
    none = type("Result", (), {"run": gail.run, "diagnostics": None, "steps": steps})  # an old curves.csv's run
    assert ([figures._is_offpolicy_adversarial(r) for r in (dac, dac_vr, gail, sac, recorded, none)] ==
            [True, True, False, False, True, False])
    written = []
    figures.offpolicy_diagnostics([gail, sac, none], str(tmp_path / "none.png"), written)
    assert written == [] and not (tmp_path / "none.png").exists()
    figures.offpolicy_diagnostics([gail, dac, sac, dac_vr, recorded], str(tmp_path / "d.png"), written)
    assert written == [str(tmp_path / "d.png")] and (tmp_path / "d.png").stat().st_size > 10000
    # A run of one study beside one merged from a curves.csv: on the sparser one's steps, the other interpolated.
    common, rows = figures._on_common_steps([(dac.steps, np.arange(5.0)), (recorded.steps, np.array([0.0, 4.0, 8.0]))])
    assert list(common) == [1000.0, 3000.0, 5000.0] and rows.tolist() == [[0.0, 2.0, 4.0], [0.0, 4.0, 8.0]]


def test_the_diagnostics_table_gives_medians_over_seeds_and_the_terms_size_off_policy_only():
    def result(algo, variant, seed, d_loss, critic_loss, policy_accuracy, params=None):
        run = type("Run", (), {"task": "hopper", "variant": variant, "algo": algo, "seed": seed,
                               "params": params or {}})
        final = {"d_loss": d_loss, "disc_expert_accuracy": 0.9, "disc_policy_accuracy": policy_accuracy,
                 "advantage_variance": 10.0 * seed, "critic_loss": critic_loss}
        return type("Result", (), {"run": run, "final": final})

    vr = {"vr_lambda": 0.1}
    results = [result("dac", "vr", 1, 1.0, 4.0, 0.8, vr), result("dac", "vr", 2, 0.5, 4.0, 0.6, vr),
               result("dac", "vr", 3, 0.8, 8.0, 0.7, vr), result("dac", "plain", 1, 0.4, 2.0, 0.9),
               result("gail", "main", 1, 1.2, 0.0, 0.5), result("gail", "main", 2, 1.3, math.nan, 0.6),
               result("bc", "main", 1, 0.0, 0.0, 0.0)]
    lines = aggregate.diagnostics_lines(results)
    # f / D-loss per run: 2, 4, 5 (median 4), times vr_lambda 0.1; plain dac has no vr_lambda of its own.
    assert lines[2:] == ["| hopper | vr | dac | 3 | 0.800 | 0.900 | 0.700 | 20.00 | 4.00 | 0.400 |",
                         "| hopper | plain | dac | 1 | 0.400 | 0.900 | 0.900 | 10.00 | 2.50 | - |",
                         "| hopper | main | gail | 2 | 1.250 | 0.900 | 0.550 | 15.00 | - | - |"]
    assert aggregate.diagnostics_lines(results[-1:]) == ["(no run with a discriminator)"]


def test_the_lambda_sweep_draws_the_swept_algorithm_without_the_term_as_its_baseline(tmp_path, monkeypatch):
    def result(algo, variant, lam, score):
        params = {} if lam is None else {"vr_lambda": lam}
        run = type("Run", (), {"task": "hopper", "variant": variant, "algo": algo, "params": params})
        return type("Result", (), {"run": run, "score": score})

    variants = {"raw_obs": {}, "lam0.01": {"params": {"vr_lambda": 0.01}}, "lam0.1": {"params": {"vr_lambda": 0.1}}}
    sweep = [result("dac", "lam0.01", 0.01, 0.9), result("dac", "lam0.1", 0.1, 0.5)]
    plain = [result("dac", "raw_obs", None, s) for s in (0.95, 0.94, 0.93)]
    lines = []
    monkeypatch.setattr(figures.plt.Axes, "axhline", lambda ax, y, **kw: lines.append((kw["label"], y)))
    figures.lambda_sweep(sweep + plain + [result("gail", "raw_obs", None, 0.2)], variants,
                         str(tmp_path / "lambda.png"), [])
    assert lines == [("dac, no term", pytest.approx(0.94))]
    assert (tmp_path / "lambda.png").stat().st_size > 10000


def test_score_against_demonstrations_draws_a_line_per_algorithm_and_form_of_its_variants(tmp_path, monkeypatch):
    def result(algo, variant, demos, score):
        run = type("Run", (), {"task": "hopper", "variant": variant, "algo": algo, "demos": demos})
        return type("Result", (), {"run": run, "score": score})

    on_policy = {"algorithms": ["gail_gp"], "num_envs": 8, "steps": None}
    variants = {"dac": {}, "demos_1": {"demos": 1}, "demos_10": {"demos": 10},
                "vr": {"params": {"vr_lambda": 0.03}}, "demos_1_vr": {"demos": 1, "params": {"vr_lambda": 0.03}},
                "main": on_policy, "demos_1_on_policy": dict(on_policy, demos=1),
                "lonely": {"demos": 2, "params": {"gp_coef": 5}}}
    results = [result("dac", "dac", 4, 0.9), result("dac", "demos_1", 1, 0.5), result("dac", "demos_10", 10, 0.95),
               result("dac", "vr", 4, 0.8), result("dac", "demos_1_vr", 1, 0.6), result("gail_gp", "main", 4, 0.7),
               result("gail_gp", "demos_1_on_policy", 1, 0.3), result("dac", "lonely", 2, 0.1)]
    drawn = []
    monkeypatch.setattr(figures, "_iqm_errorbar", lambda ax, xs, scores, **style: drawn.append(
        (style["label"], xs, scores, style["color"])))
    figures.score_vs_demos(results, variants, str(tmp_path / "demos.png"), [])
    assert drawn == [("dac", [1, 4, 10], [[0.5], [0.9], [0.95]], "tab:cyan"),
                     ("dac (vr_lambda 0.03)", [1, 4], [[0.6], [0.8]], None),
                     ("gail_gp", [1, 4], [[0.3], [0.7]], "tab:green")]


def test_bad_study_files_are_refused_naming_the_problem(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("tasks: [hopper]\nalgorithms: [gail]\nseeds: [1]\nlamda: 0.1\n")
    with pytest.raises(spec.StudyError, match="lamda"):
        spec.load(str(bad), package_dir)
    bad.write_text("tasks: [hopper]\nalgorithms: [gial]\nseeds: [1]\n")
    with pytest.raises(spec.StudyError, match="unknown algorithm 'gial'"):
        spec.load(str(bad), package_dir)
    bad.write_text("tasks: [hoper]\nalgorithms: [gail]\nseeds: [1]\n")
    with pytest.raises(spec.StudyError, match="unknown task 'hoper'"):
        spec.load(str(bad), package_dir)
    result = subprocess.run([sys.executable, STUDY, str(bad)], capture_output=True, text=True)
    assert result.returncode == 2 and "hoper" in result.stderr


def test_variants_expand_with_their_overrides():
    name, runs, _, _ = spec.load(os.path.join(package_dir, "config", "studies", "paper.yaml"), package_dir)
    assert name == "paper"
    keys = {r.key: r for r in runs}
    assert len(keys) == len(runs)
    few = [r for r in runs if r.variant == "demos_1"]
    assert few and all(r.demos == 1 for r in few)
    long = [r for r in runs if r.variant == "long"]
    assert long and all(r.steps == 3 * 1000000 for r in long if r.task == "hopper")


def test_steps_may_be_given_per_task_with_a_default(tmp_path):  # its refusals: test_study_options.py
    study = tmp_path / "steps.yaml"
    study.write_text("tasks: [hopper, inverted_pendulum, reacher]\nalgorithms: [dac]\nseeds: [1]\n"
                     "steps: {inverted_pendulum: 200000, default: 1000000}\n")
    _, runs, _, _ = spec.load(str(study), package_dir)
    assert [(r.task, r.steps) for r in runs] == [("hopper", 1000000), ("inverted_pendulum", 200000),
                                                 ("reacher", 1000000)]
    # continues too: each task's shorter run, or none.
    study.write_text(study.read_text() + "continues: {hopper: small/raw_obs, reacher: null, default: small/main}\n")
    assert [r.continues for r in spec.load(str(study), package_dir)[1]] == [("small", "raw_obs"), ("small", "main"),
                                                                           None]
    # An on-policy variant beside them: its own env count, and each task's own budget.
    study.write_text("tasks: [hopper, reacher]\nalgorithms: [dac]\nseeds: [1]\nnum_envs: 1\nsteps: {default: 1000}\n"
                     "variants:\n  replay: {}\n  rollout: {algorithms: [gail_gp], num_envs: 8, steps: null}\n")
    _, runs, _, _ = spec.load(str(study), package_dir)
    assert [(r.variant, r.algo, r.num_envs, r.steps) for r in runs if r.task == "hopper"] == [
        ("replay", "dac", 1, 1000), ("rollout", "gail_gp", 8, spec._task_budget(package_dir, "hopper"))]


def test_a_study_compares_the_pairs_it_names_across_variants_by_their_steps_to_0_9():
    compare = [(("replay", "dac"), ("main", "gail_gp"))]  # compare: [[replay/dac, main/gail_gp]]

    def row(task, variant, algo, steps, reached):
        return {"task": task, "variant": variant, "algorithm": algo, "steps_to_0.9_mean": steps, "reached_0.9": reached}
    rows = [row("hopper", "main", "gail_gp", 561000.0, "5/5"), row("hopper", "replay", "dac", 110000.0, "3/3"),
            row("reacher", "main", "gail_gp", math.nan, "0/3"), row("reacher", "replay", "dac", 90000.0, "2/3"),
            row("all", "replay", "dac", 100000.0, "5/6"), row("ant", "replay", "dac", math.nan, "0/3"),
            row("ant", "main", "gail_gp", 2500000.0, "1/3")]
    budgets = {("reacher", "main", "gail_gp"): 1000000}
    assert aggregate.speedup_lines(rows, compare, budgets) == [
        "- hopper: replay/dac reaches 0.9 in 0.11M env steps, main/gail_gp in 0.56M: 80% fewer, a ratio of 5.10 "
        "(3/3 vs 5/5 seeds reach it)",
        "- reacher: replay/dac reaches 0.9 in 0.09M env steps, main/gail_gp on no seed in its 1.00M: a ratio above "
        "11.1 (2/3 vs 0/3 seeds reach it)",
        "- ant: 0.9 reached by 0/3 replay/dac and 1/3 main/gail_gp seeds: no step ratio"]
    # Within one variant the pair is named by its algorithms, and slower is "more".
    rows = [row("hopper", "main", "gail", 100000.0, "3/3"), row("hopper", "main", "gail_vr", 120000.0, "3/3")]
    assert aggregate.speedup_lines(rows, [(("main", "gail_vr"), ("main", "gail"))], {}) == [
        "- hopper (main): gail_vr reaches 0.9 in 0.12M env steps, gail in 0.10M: 20% more, a ratio of 0.83 "
        "(3/3 vs 3/3 seeds reach it)"]


def test_the_settings_list_as_every_runs_only_the_parameters_all_runs_share(tmp_path):
    study = tmp_path / "mixed.yaml"
    study.write_text("tasks: [hopper]\nalgorithms: [dac]\nseeds: [1]\nparams: {gp_coef: 5}\n"
                     "variants:\n  a: {params: {absorbing: false}}\n  b: {}\n")
    _, runs, variants, _ = spec.load(str(study), package_dir)
    assert sorted(r.params.get("absorbing", True) for r in runs) == [False, True]
    lines = aggregate._settings(runs, variants, [])
    assert [l for l in lines if l.startswith("- parameters of every run")] == ["- parameters of every run: `gp_coef: 5`"]


def test_demos_bag_names_each_tasks_bag_and_a_missing_one_fails_its_run(tmp_path):
    study = tmp_path / "bags.yaml"
    study.write_text("tasks: [hopper, reacher]\nalgorithms: [gail]\nseeds: [1]\n"
                     "variants:\n  shipped: {}\n  other: {demos_bag: \"build/none/{task}.bag\"}\n")
    _, runs, _, _ = spec.load(str(study), package_dir)
    bags = {r.key: r.demos_bag for r in runs}
    assert bags["hopper/shipped/gail/1"] is None
    assert bags["reacher/other/gail/1"] == os.path.join(package_dir, "build", "none", "reacher.bag")
    commands = {r.key: runner.launch_command(r, "/out", 1, 11311) for r in runs}
    assert not any(a.startswith("demos:=") for a in commands["hopper/shipped/gail/1"])
    assert commands["reacher/other/gail/1"][-1] == "demos:=" + bags["reacher/other/gail/1"]
    with pytest.raises(RuntimeError, match="reacher/other/gail/1: its demonstrations .*none/reacher.bag do not exist"):
        runner.execute(next(r for r in runs if r.key == "reacher/other/gail/1"), str(tmp_path / "root"), 1)
    assert not (tmp_path / "root").exists()  # refused before anything was written
    study.write_text("tasks: [hopper]\nalgorithms: [gail]\nseeds: [1]\ndemos_bag: data/demos/hopper\n")
    with pytest.raises(spec.StudyError, match="demos_bag must be a .bag path"):
        spec.load(str(study), package_dir)


def test_a_result_counts_only_for_the_run_it_names(tmp_path):
    study = tmp_path / "one.yaml"
    study.write_text("tasks: [hopper]\nalgorithms: [gail, gail_vr]\nseeds: [1, 2]\nsteps: 4096\n")
    _, runs, _, _ = spec.load(str(study), package_dir)
    run = next(r for r in runs if r.key == "hopper/default/gail/1")
    root = str(tmp_path / "root")
    os.makedirs(run.directory(root))
    result = os.path.join(run.directory(root), "result.txt")
    assert not runner.is_done(run, root)
    for header, done in [("task hopper, algorithm gail, seed 1, 4096 env steps, 2 iterations", True),
                         ("task hopper, algorithm gail, seed 1, 6144 env steps, 3 iterations", True),
                         ("task hopper, algorithm gail_vr, seed 1, 4096 env steps, 2 iterations", False),
                         ("task hopper, algorithm gail, seed 2, 4096 env steps, 2 iterations", False),
                         ("task walker2d, algorithm gail, seed 1, 4096 env steps, 2 iterations", False),
                         ("task hopper, algorithm gail, seed 1, 2048 env steps, 1 iterations", False),
                         ("normalized score 0.9", False)]:
        with open(result, "w") as f:
            f.write(header + "\nnormalized score 0.500\n")
        assert runner.is_done(run, root) == done, header


def without_wall_clock(path):
    rows = list(csv.DictReader(open(path)))
    for r in rows:
        del r["env_steps_per_sec"]
    return rows


def run_study(root, *args):
    return subprocess.run([sys.executable, STUDY, TINY, "--root", str(root), *args], capture_output=True, text=True,
                          timeout=600)


def test_tiny_study_runs_resumes_prints_commands_aggregates_and_merges(tmp_path):
    first = run_study(tmp_path, "--jobs", "2")
    assert first.returncode == 0, first.stdout + first.stderr
    assert "4 runs, 0 done, 4 to run" in first.stdout
    assert first.stdout.count("ok in") == 4
    runs = tmp_path / "tiny_study" / "inverted_pendulum" / "default"
    for algo in ("gail", "gail_vr"):
        for seed in (1, 2):
            d = runs / algo / str(seed)
            assert (d / "result.txt").exists()
            rows = list(csv.DictReader(open(d / "progress.csv")))
            assert [int(r["env_steps"]) for r in rows] == [2048, 4096]  # 8 envs x 256 steps, 2 iterations
    summary = list(csv.DictReader(open(tmp_path / "tiny_study" / "aggregate" / "summary.csv")))
    assert [(r["algorithm"], r["seeds"]) for r in summary] == [("gail", "2"), ("gail_vr", "2")]
    for f in ("curves_default.png", "reward_distribution_default.png", "dloss_gradnorm_default.png",
              "curves_by_task.png"):
        assert (tmp_path / "tiny_study" / "aggregate" / f).stat().st_size > 10000

    # Resume: only the run whose result is gone runs again, and the others stay as they were.
    kept = (runs / "gail" / "1" / "progress.csv").stat().st_mtime_ns
    redo = runs / "gail_vr" / "2"
    before = without_wall_clock(redo / "progress.csv")
    (redo / "result.txt").unlink()
    cmds = run_study(tmp_path, "--print-commands")
    assert cmds.returncode == 0 and cmds.stdout.strip().count("\n") == 0
    assert cmds.stdout.strip().endswith("--run inverted_pendulum/default/gail_vr/2")
    again = run_study(tmp_path, "--jobs", "2")
    assert again.returncode == 0, again.stdout + again.stderr
    assert "4 runs, 3 done, 1 to run" in again.stdout
    assert (runs / "gail" / "1" / "progress.csv").stat().st_mtime_ns == kept
    assert without_wall_clock(redo / "progress.csv") == before  # the same seed trains bitwise the same

    part = run_study(tmp_path, "--aggregate", "--only", "*/gail/*", "--out", str(tmp_path / "part"))
    assert part.returncode == 0 and "2 runs aggregated" in part.stdout
    assert run_study(tmp_path, "--only", "hopper/*").returncode == 2

    out = tmp_path / "published"
    agg = run_study(tmp_path, "--aggregate", "--out", str(out))
    assert agg.returncode == 0 and "4 runs aggregated" in agg.stdout
    assert (out / "summary.md").read_text().count("| inverted_pendulum |") == 2
    assert len((out / "runs.csv").read_text().strip().splitlines()) == 5
    # Each run's end state: the median of its last iterations (at most 50; these runs have fewer).
    table = list(csv.DictReader(open(out / "runs.csv")))
    row = next(r for r in table if r["algorithm"] == "gail" and r["seed"] == "1")
    d_loss = [float(r["d_loss"]) for r in csv.DictReader(open(runs / "gail" / "1" / "progress.csv"))][-50:]
    assert float(row["final_d_loss"]) == pytest.approx(statistics.median(d_loss), rel=1e-5)
    assert 0 <= float(row["final_disc_expert_accuracy"]) <= 1
    assert row["final_critic_loss"] == "0"  # on policy: no replay critic
    # The page carries the end states' table: gail's row, no f / D-loss on policy.
    gail_rows = [l for l in (out / "README.md").read_text().splitlines() if l.startswith("| inverted_pendulum | ")
                 and "| gail | 2 | " in l and l.endswith("| - | - |")]
    assert len(gail_rows) == 1 and (out / "diagnostics.md").read_text().count("| gail |") == 1
    wall = json.load(open(runs / "gail" / "1" / "run.json"))["wall_seconds"]
    assert row["wall_seconds"] == f"{wall:.0f}" and wall > 0
    # curves.csv: each run's training curve at its (here: both) iterations, as normalized scores.
    curve = [r for r in csv.DictReader(open(out / "curves.csv")) if r["algorithm"] == "gail" and r["seed"] == "1"]
    assert [int(r["env_steps"]) for r in curve] == [2048, 4096]
    assert float(curve[-1]["d_loss"]) == pytest.approx(d_loss[-1], rel=1e-5)  # and the diagnostics beside it
    expert, random_ = float(row["expert_return"]), float(row["random_return"])
    true_return = float(list(csv.DictReader(open(runs / "gail" / "1" / "progress.csv")))[-1]["true_return"])
    assert float(curve[-1]["training_score"]) == pytest.approx((true_return - random_) / (expert - random_), rel=1e-5)

    # The study's page: question (the study file's leading comment), command, settings, table,
    # figures; the verdict below the end mark is the author's and survives the next aggregate.
    page = (out / "README.md").read_text()
    for part_of_page in ("# Study `tiny_study`", "## Question\n\nThe study runner's end-to-end test",
                         "rosrun gail_vr study ", "- 4 runs (4 with a result): tasks inverted_pendulum; algorithms "
                         "gail, gail_vr; seeds 1, 2.", "inverted_pendulum 4,096", "| inverted_pendulum | default | gail |",
                         "![curves_default.png](curves_default.png)", "- binaries: gail_vr ", "## Verdict"):
        assert part_of_page in page, page
    (out / "README.md").write_text(page.split(aggregate.END)[0] + aggregate.END + "\n\n## Verdict\n\nGAIL wins.\n")
    assert run_study(tmp_path, "--aggregate", "--out", str(out)).returncode == 0
    again = (out / "README.md").read_text()
    assert again.endswith(aggregate.END + "\n\n## Verdict\n\nGAIL wins.\n") and again.count("## Verdict") == 1
    assert "| inverted_pendulum | default | gail_vr |" in again
    (tmp_path / "part" / "README.md").write_text("# A page written by hand\n")
    kept_page = run_study(tmp_path, "--aggregate", "--only", "*/gail/*", "--out", str(tmp_path / "part"))
    assert "README.md has no marks of ours: left as it is" in kept_page.stdout
    assert (tmp_path / "part" / "README.md").read_text() == "# A page written by hand\n"

    # A run whose directory is gone counts from an earlier aggregate's runs.csv (--merge): the
    # same records and scores, with the curve figures drawn from the other three runs.
    shutil.rmtree(redo)
    merged = tmp_path / "merged"
    m = run_study(tmp_path, "--aggregate", "--merge", str(out / "runs.csv"), "--out", str(merged))
    assert m.returncode == 0, m.stdout + m.stderr
    assert "1 run(s) from" in m.stdout and "4 runs aggregated" in m.stdout
    assert (merged / "runs.csv").read_text() == (out / "runs.csv").read_text()
    assert (merged / "curves.csv").read_text() == (out / "curves.csv").read_text()  # its curve read back
    scores = ["score_mean", "score_iqm", "score_ci_low", "score_ci_high", "reached_0.9"]
    assert ([{k: r[k] for k in scores} for r in csv.DictReader(open(merged / "summary.csv"))] ==
            [{k: r[k] for k in scores} for r in csv.DictReader(open(out / "summary.csv"))])
    assert (merged / "curves_default.png").stat().st_size > 10000
    # ...and is not run again: with --merge the study has nothing left to run.
    not_again = run_study(tmp_path, "--merge", str(out / "runs.csv"))
    assert not_again.returncode == 0, not_again.stdout + not_again.stderr
    assert f"4 runs, 3 done, 1 from {out / 'runs.csv'}, 0 to run" in not_again.stdout
    assert "ok in" not in not_again.stdout and not redo.exists()
    assert run_study(tmp_path, "--print-commands", "--merge", str(out / "runs.csv")).stdout == ""
    assert run_study(tmp_path, "--print-commands").stdout.strip().endswith("--run inverted_pendulum/default/gail_vr/2")
    without = run_study(tmp_path, "--aggregate", "--out", str(tmp_path / "without"))
    assert without.returncode == 0 and "3 runs aggregated" in without.stdout

    # A runs.csv from before wall_seconds and final_critic_loss were kept merges, its runs' values unknown.
    old = tmp_path / "old"
    old.mkdir()
    with open(out / "runs.csv") as f, open(old / "runs.csv", "w", newline="") as g:
        rows = list(csv.DictReader(f))
        w = csv.DictWriter(g, fieldnames=[c for c in rows[0] if c not in ("wall_seconds", "final_critic_loss")],
                           extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    m = run_study(tmp_path, "--aggregate", "--merge", str(old / "runs.csv"), "--out", str(tmp_path / "from_old"))
    assert m.returncode == 0, m.stdout + m.stderr
    redone = next(r for r in csv.DictReader(open(tmp_path / "from_old" / "runs.csv")) if r["algorithm"] == "gail_vr"
                  and r["seed"] == "2")
    assert redone["wall_seconds"] == "" and redone["final_critic_loss"] == ""
    # A curves.csv from before the diagnostics were kept merges too: its runs' curves drawn, their
    # diagnostics unknown (empty cells).
    with open(out / "curves.csv") as f, open(old / "curves.csv", "w", newline="") as g:
        w = csv.DictWriter(g, fieldnames=aggregate.CURVE_COLUMNS_BEFORE_DIAGNOSTICS, extrasaction="ignore")
        w.writeheader()
        w.writerows(csv.DictReader(f))
    m = run_study(tmp_path, "--aggregate", "--merge", str(old / "runs.csv"), "--out", str(tmp_path / "from_old"))
    assert m.returncode == 0, m.stdout + m.stderr
    redone = [r for r in csv.DictReader(open(tmp_path / "from_old" / "curves.csv")) if r["algorithm"] == "gail_vr"
              and r["seed"] == "2"]
    assert [r["env_steps"] for r in redone] == ["2048", "4096"] and all(r["d_loss"] == "" for r in redone)
    (old / "curves.csv").write_text("task,seed,score\n")
    refused = run_study(tmp_path, "--aggregate", "--merge", str(old / "runs.csv"))
    assert refused.returncode == 2 and "curves.csv: not a study's curves.csv" in refused.stderr

    bad = tmp_path / "bad.csv"
    bad.write_text("task,seed\ninverted_pendulum,1\n")
    refused = run_study(tmp_path, "--aggregate", "--merge", str(bad))
    assert refused.returncode == 2
    assert "bad.csv: not a study's runs.csv, it has no column variant" in refused.stderr


def test_a_learner_on_the_true_reward_is_scored_against_the_demonstrations_the_others_are_given(tmp_path):
    study = tmp_path / "reference.yaml"
    study.write_text("tasks: [inverted_pendulum]\nalgorithms: [gail, sac]\nseeds: [1]\ndemos: 2\nnum_envs: 1\n"
                     "steps: 2048\nparams: {eval_episodes: 2}\n")
    p = subprocess.run([sys.executable, STUDY, str(study), "--root", str(tmp_path)], capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "expert (demonstrations)" not in (tmp_path / "reference/inverted_pendulum/default/sac/1/result.txt").read_text()
    rows = {r["algorithm"]: r for r in csv.DictReader(open(tmp_path / "reference" / "aggregate" / "runs.csv"))}
    assert float(rows["sac"]["expert_return"]) == pytest.approx(float(rows["gail"]["expert_return"]), abs=0.005)
    sac = rows["sac"]
    expected = (float(sac["policy_return"]) - float(sac["random_return"])) / (float(sac["expert_return"]) -
                                                                            float(sac["random_return"]))
    assert float(sac["score"]) == pytest.approx(expected, abs=1e-6)
    bag = os.path.join(package_dir, "data", "demos", "inverted_pendulum.bag")
    with pytest.raises(ValueError, match=r"run/result.txt has no expert return, and .*inverted_pendulum.bag holds \d+ "
                                         r"episodes on /expert/transition, not the 100000 it needs"):
        aggregate.demonstrations_return(bag, 100000, "run")
    with pytest.raises(ValueError, match=r"run/result.txt has no expert return, and /nonexistent.bag cannot be read"):
        aggregate.demonstrations_return("/nonexistent.bag", 2, "run")


def test_a_run_continues_a_shorter_finished_one_bit_for_bit_the_longer_run(tmp_path):
    study = tmp_path / "cont.yaml"
    study.write_text("tasks: [inverted_pendulum]\nalgorithms: [dac]\nseeds: [1]\ndemos: 2\nnum_envs: 1\n"
                     "params: {num_steps: 256, eval_episodes: 2, sac: {hidden: [16, 16]}, "
                     "discriminator: {hidden: [16, 16]}, replay: {learning_starts: 256, batch_size: 32}}\n"
                     "variants:\n  short: {steps: 512}\n  long: {steps: 1024, continues: cont/short}\n"
                     "  fresh: {steps: 1024}\n  same: {steps: 512, continues: cont/short}\n"
                     "  other: {steps: 1024, continues: cont/short, params: {vr_lambda: 0.01}}\n"
                     "  after_longer: {steps: 512, continues: cont/long}\n")
    p = subprocess.run([sys.executable, STUDY, str(study), "--root", str(tmp_path), "--jobs", "1"],
                       capture_output=True, text=True, timeout=600)
    runs = tmp_path / "cont" / "inverted_pendulum"
    d = {v: runs / v / "dac" / "1" for v in ("short", "long", "fresh", "same", "other", "after_longer")}
    # The other learning parameters are the trainer's to refuse, and the study says where the run came from.
    assert p.returncode == 1, p.stdout + p.stderr
    assert f"inverted_pendulum/other/dac/1 FAILED: run inverted_pendulum/other/dac/1 failed: the session exited " \
           f"with status 2 (see {d['other'] / 'train.log'}; it went on from {d['short']} (the study file's " \
           f"continues): the log says what differs)" in p.stdout
    assert "other learning parameters (vr_lambda: 0 -> 0.01)" in (d["other"] / "train.log").read_text()

    def result(v):  # without the lines naming the run's own files
        return [l for l in (d[v] / "result.txt").read_text().splitlines() if ": /" not in l]
    assert without_wall_clock(d["long"] / "progress.csv") == without_wall_clock(d["fresh"] / "progress.csv")
    assert len(without_wall_clock(d["long"] / "progress.csv")) == 4 and result("long") == result("fresh")
    assert without_wall_clock(d["same"] / "progress.csv") == without_wall_clock(d["short"] / "progress.csv")
    assert result("same") == result("short")  # at its source's budget: only the evaluation runs again
    assert "resumed from the final checkpoint of " + str(d["short"]) in (d["long"] / "train.log").read_text()
    attempts = json.load(open(d["long"] / "attempts.json"))["attempts"]
    short = json.load(open(d["short"] / "attempts.json"))["attempts"]
    assert [(a["resumed"], a.get("run")) for a in attempts] == [(False, str(d["short"])), (True, None)]
    assert attempts[0]["wall_seconds"] == short[0]["wall_seconds"]  # the whole run's cost: both sessions
    assert json.load(open(d["long"] / "run.json"))["sessions"] == 2
    # A longer run is not this one's beginning: this one starts afresh.
    assert json.load(open(d["after_longer"] / "run.json"))["sessions"] == 1
    assert without_wall_clock(d["after_longer"] / "progress.csv") == without_wall_clock(d["short"] / "progress.csv")
    assert not runner.continued_run(next(r for r in spec.load(str(study), package_dir)[1] if r.variant == "fresh"),
                                    str(tmp_path))


def test_only_an_interrupted_run_of_the_same_identity_with_a_checkpoint_is_resumable(tmp_path):
    study = tmp_path / "one.yaml"
    study.write_text("tasks: [hopper]\nalgorithms: [dac]\nseeds: [1]\nsteps: 4096\n")
    _, (run,), _, _ = spec.load(str(study), package_dir)
    out = str(tmp_path / "run")
    assert runner.resumable_attempts(run, out) is None  # no directory
    os.makedirs(out)
    interrupted = [{"resumed": False, "started": 0.0, "wall_seconds": None}]
    runner.write_attempts(run, out, interrupted)
    assert runner.resumable_attempts(run, out) is None  # killed before its first checkpoint
    open(os.path.join(out, "checkpoint.ck"), "w").close()
    assert runner.resumable_attempts(run, out) == interrupted
    other = spec.Run(run.study, run.task, run.variant, run.algo, run.seed, run.demos, 8192, run.params,
                     run.subsample, run.num_envs)
    assert runner.resumable_attempts(other, out) is None  # the study file now asks for another budget
    open(os.path.join(out, "run.json"), "w").close()
    assert runner.resumable_attempts(run, out) is None  # a finished run whose result was deleted


def test_a_killed_run_resumes_from_its_checkpoint_bit_for_bit(tmp_path):
    # 8 iterations of 2048 env steps, a checkpoint after each; the study is killed (SIGKILL, every
    # process of it, as when a machine goes) after its third, and run again.
    study = tmp_path / "resume.yaml"
    study.write_text("tasks: [inverted_pendulum]\nalgorithms: [gail]\nseeds: [1]\ndemos: 2\nsteps: 16384\n"
                     "params: {eval_episodes: 4, checkpoint_every: 1}\n")
    straight, killed = tmp_path / "straight", tmp_path / "killed"

    def study_cmd(root):
        return [sys.executable, STUDY, str(study), "--root", str(root)]

    done = subprocess.run(study_cmd(straight), capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    run_dir = lambda root: root / "resume" / "inverted_pendulum" / "default" / "gail" / "1"
    proc = subprocess.Popen(study_cmd(killed), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    progress = run_dir(killed) / "progress.csv"
    deadline = time.monotonic() + 300
    while not (progress.exists() and len(progress.read_text().splitlines()) >= 4):  # the header and 3 rows
        assert proc.poll() is None and time.monotonic() < deadline, "the run ended before it could be killed"
        time.sleep(0.05)
    subprocess.run(["pkill", "-KILL", "-f", str(killed)])  # the study, roslaunch, the master and the trainer
    proc.wait(timeout=30)
    rows_at_kill = len(progress.read_text().splitlines()) - 1
    assert 3 <= rows_at_kill < 8 and not (run_dir(killed) / "result.txt").exists()

    again = subprocess.run(study_cmd(killed), capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stdout + again.stderr
    assert "1 runs, 0 done, 1 to run (1 resumed from a checkpoint)" in again.stdout
    log = (run_dir(killed) / "train.log").read_text()
    assert "session 2 of this run, resumed from its checkpoint" in log and "resumed from" in log.split("session 2")[1]
    assert without_wall_clock(progress) == without_wall_clock(run_dir(straight) / "progress.csv")
    result = lambda root: (run_dir(root) / "result.txt").read_text().splitlines()[:2]
    assert result(killed) == result(straight)
    attempts = json.load(open(run_dir(killed) / "attempts.json"))["attempts"]
    assert [(a["resumed"], a.get("interrupted", False)) for a in attempts] == [(False, True), (True, False)]
    assert all(a["wall_seconds"] > 0 for a in attempts)
    record = json.load(open(run_dir(killed) / "run.json"))
    assert record["sessions"] == 2 and record["wall_seconds"] == pytest.approx(sum(a["wall_seconds"] for a in attempts))
