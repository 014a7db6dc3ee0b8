"""Collects a study's finished runs (result.txt and progress.csv, or their rows in an earlier
aggregate's runs.csv and curves.csv) into per-run records, the summary table (CSV and markdown) and
the figures."""

import csv
import functools
import json
import math
import os
import re

import numpy as np

from . import stats
from .spec import run_key

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
THRESHOLD = 0.9
# The state a run ends in, for finding why it failed (a saturated discriminator: D-loss near 0,
# both accuracies near 1, the advantage variance gone): medians over its last FINAL_WINDOW
# iterations, in runs.csv as final_<name>. Off policy, critic_loss / 2 is the critics' Bellman error f
# that GAIL-VR's term is vr_lambda times (docs/OFF_POLICY_VR.md), read off runs without the term too.
FINAL_WINDOW = 50
FINAL_COLUMNS = ["d_loss", "disc_expert_accuracy", "disc_policy_accuracy", "advantage_variance", "vr_term", "entropy",
                 "critic_loss"]
# runs.csv: one row per run, written by write_tables and read back by recorded_rows (--merge).
RUNS_COLUMNS = (["task", "variant", "algorithm", "seed", "env_steps", "policy_return", "random_return",
                 "expert_return", "score", "steps_to_0.9", "late_drop", "final_training_score"] +
                ["final_" + c for c in FINAL_COLUMNS] + ["wall_seconds"])
# Columns a runs.csv may lack: it was written before they were (its runs' values are unknown).
LATER_COLUMNS = {"wall_seconds", "final_critic_loss"}
# curves.csv, beside runs.csv: each run's normalized training curve and the off-policy diagnostics'
# columns at about CURVE_POINTS of its iterations, log-spaced in env steps, so that a later
# aggregate (--merge) still draws the curves and diagnostics of runs whose directories are gone (a
# study that spans sessions on machines that keep no build/).
CURVES = "curves.csv"
# diagnostics.md, beside summary.md: the final_ columns' medians over seeds per row of the table.
DIAGNOSTICS = "diagnostics.md"
CURVE_POINTS = 60
DIAGNOSTIC_COLUMNS = ["d_loss", "disc_policy_accuracy", "advantage_variance", "critic_loss"]
CURVE_COLUMNS = ["task", "variant", "algorithm", "seed", "env_steps", "training_score"] + DIAGNOSTIC_COLUMNS
# A curves.csv from before the diagnostics were kept: its runs' diagnostics are unknown.
CURVE_COLUMNS_BEFORE_DIAGNOSTICS = CURVE_COLUMNS[:6]


class RunResult:
    """One finished run: its final evaluation and its training curves."""

    def __init__(self, run, directory):
        self.run = run
        text = open(os.path.join(directory, "result.txt")).read()
        self.policy = _number(text, r"^policy return (\S+) \+-", directory)
        self.random = _number(text, r"^random policy return (\S+) \+-", directory)
        m = re.search(r"^expert \(demonstrations\) return (\S+)", text, re.M)
        # A learner on the environment's reward (ppo, sac, td3) loads no demonstrations and
        # reports no expert return: its score is against the episodes the others are given.
        self.expert = float(m.group(1)) if m else demonstrations_return(
            run.demos_bag or os.path.join(PACKAGE_DIR, "data", "demos", f"{run.task}.bag"), run.demos, directory)
        self.score = float(stats.normalize(self.policy, self.random, self.expert))
        with open(os.path.join(directory, "progress.csv")) as f:
            rows = list(csv.reader(f))
        header, body = rows[0], np.array(rows[1:], dtype=float)
        self.columns = {name: body[:, i] for i, name in enumerate(header)}
        self.histograms = body[:, [i for i, n in enumerate(header) if n.startswith("hist_")]]
        self.steps = self.columns["env_steps"]
        self.env_steps = int(self.steps[-1])
        self.curve = stats.normalize(self.columns["true_return"], self.random, self.expert)
        self.steps_to_threshold = stats.steps_to_threshold(self.steps, self.curve, THRESHOLD)
        self.late_drop = stats.late_drop(self.curve)
        self.final_training = float(self.curve[-1])
        # A progress.csv from before the off-policy learner has no critic_loss.
        self.final = {c: float(np.median(self.columns[c][-FINAL_WINDOW:])) if c in self.columns else math.nan
                      for c in FINAL_COLUMNS}
        self.diagnostics = ({c: self.columns[c] for c in DIAGNOSTIC_COLUMNS}
                            if all(c in self.columns for c in DIAGNOSTIC_COLUMNS) else None)  # at self.steps
        try:
            with open(os.path.join(directory, "run.json")) as f:
                self.wall_seconds = float(json.load(f)["wall_seconds"])
        except (OSError, KeyError, TypeError, ValueError):  # a run finished before the runner kept it
            self.wall_seconds = math.nan

    def kept_curve_indices(self):
        """The iterations of its curve that curves.csv keeps: about CURVE_POINTS, log-spaced."""
        return curve_indices(self.steps)


def _number_or_nan(row, column):
    """A runs.csv cell, NaN where it is empty or the column is one a runs.csv may lack."""
    return float(row.get(column) or math.nan)


def _cell(value, spec):
    """A runs.csv cell: empty for an unknown (NaN) value, the inverse of _number_or_nan."""
    return "" if math.isnan(value) else format(value, spec)


class RecordedRun:
    """A run known by its rows in an earlier aggregate's runs.csv and curves.csv alone (its
    directory was on another machine or another day's): it counts in the tables and score
    figures, and in the curve and diagnostics figures when curves.csv holds its curve; the other
    columns of its progress.csv are gone."""

    columns = None

    def __init__(self, run, row, curve=None):
        self.run = run
        self.steps, self.curve, self.diagnostics = curve if curve else (None, None, None)
        self.policy, self.random, self.expert = (float(row[k]) for k in ("policy_return", "random_return",
                                                                         "expert_return"))
        self.score = float(stats.normalize(self.policy, self.random, self.expert))
        self.env_steps = int(row["env_steps"])
        self.steps_to_threshold = int(row["steps_to_0.9"]) if row["steps_to_0.9"] else None
        self.late_drop = float(row["late_drop"])
        self.final_training = float(row["final_training_score"])
        self.final = {c: _number_or_nan(row, "final_" + c) for c in FINAL_COLUMNS}
        self.wall_seconds = _number_or_nan(row, "wall_seconds")

    def kept_curve_indices(self):
        """Every point of its curve: curves.csv kept only these already."""
        return range(len(self.steps))


@functools.lru_cache(maxsize=None)
def _episode_returns(bag):
    """The bag's episode returns on /expert/transition, in episode order."""
    import rosbag  # here only: nothing else of the aggregate needs ROS

    returns = {}
    with rosbag.Bag(bag) as b:
        for _, msg, _ in b.read_messages(topics=["/expert/transition"]):
            returns[msg.episode] = returns.get(msg.episode, 0.0) + msg.reward
    return tuple(returns[k] for k in sorted(returns))


def demonstrations_return(bag, episodes, directory):
    """The mean return of the bag's first `episodes` episodes (0 or None: all), as the trainer
    computes the expert return of the demonstrations it is given."""
    import rosbag

    try:
        returns = _episode_returns(bag)
    except (OSError, rosbag.ROSBagException) as e:
        raise ValueError(f"{directory}/result.txt has no expert return, and {bag} cannot be read: {e}") from None
    if not returns or len(returns) < (episodes or 0):
        raise ValueError(f"{directory}/result.txt has no expert return, and {bag} holds {len(returns)} episodes on "
                         f"/expert/transition, not the {episodes} it needs")
    first = returns[:episodes or None]
    return sum(first) / len(first)


def curve_indices(steps, points=CURVE_POINTS):
    """Indices of about `points` iterations, log-spaced in env steps, the first and last among them."""
    targets = np.geomspace(max(steps[0], 1), max(steps[-1], 1), points)
    return np.unique(np.clip(np.searchsorted(steps, targets), 0, len(steps) - 1))


def _read_curves(path):
    """Run key -> (env steps, training score, {diagnostic column: values} or None where curves.csv
    has none of them) from a curves.csv; {} when there is none."""
    if not os.path.exists(path):
        return {}
    points = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames not in (CURVE_COLUMNS, CURVE_COLUMNS_BEFORE_DIAGNOSTICS):
            raise ValueError(f"{path}: not a study's curves.csv, its columns are not {', '.join(CURVE_COLUMNS)}")
        for row in reader:
            key = run_key(row["task"], row["variant"], row["algorithm"], row["seed"])
            points.setdefault(key, []).append([float(row["env_steps"]), float(row["training_score"])] +
                                              [_number_or_nan(row, c) for c in DIAGNOSTIC_COLUMNS])
    curves = {}
    for key, p in points.items():
        table = np.array(p)
        diagnostics = table[:, 2:]
        curves[key] = (table[:, 0], table[:, 1], None if np.all(np.isnan(diagnostics)) else
                       {c: diagnostics[:, i] for i, c in enumerate(DIAGNOSTIC_COLUMNS)})
    return curves


def recorded_rows(paths):
    """The records of earlier aggregates by run key (TASK/VARIANT/ALGO/SEED): (runs.csv path, its
    row, the run's curve from the curves.csv beside it or None); where two files hold the same run,
    the first one named wins."""
    rows = {}
    for path in paths:
        curves = _read_curves(os.path.join(os.path.dirname(path), CURVES))
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = [c for c in RUNS_COLUMNS if c not in (reader.fieldnames or []) and c not in LATER_COLUMNS]
            if missing:
                raise ValueError(f"{path}: not a study's runs.csv, it has no column {', '.join(missing)}")
            for row in reader:
                key = run_key(row["task"], row["variant"], row["algorithm"], row["seed"])
                rows.setdefault(key, (path, row, curves.get(key)))
    return rows


def _number(text, pattern, directory):
    m = re.search(pattern, text, re.M)
    if not m:
        raise ValueError(f"{directory}/result.txt: no line matching '{pattern}'")
    return float(m.group(1))


def collect(runs, root, recorded=None):
    """RunResults of the finished runs; for a run without a result in root, its RecordedRun if
    `recorded` (recorded_rows) holds it; and the keys of the others."""
    done, missing = [], []
    for run in runs:
        d = run.directory(root)
        if os.path.exists(os.path.join(d, "result.txt")):
            done.append(RunResult(run, d))
        elif recorded and run.key in recorded:
            path, row, curve = recorded[run.key]
            try:
                done.append(RecordedRun(run, row, curve))
            except (TypeError, ValueError) as e:  # a number that does not parse, a row cut short
                raise ValueError(f"{path}: the row of {run.key} is not a run's record ({e})") from None
        else:
            missing.append(run.key)
    return done, missing


def group_by(results, *fields):
    """Runs by the tuple of their run's fields, in the order they came."""
    out = {}
    for r in results:
        out.setdefault(tuple(getattr(r.run, f) for f in fields), []).append(r)
    return out


SUMMARY_FIELDS = ["task", "variant", "algorithm", "seeds", "score_mean", "score_std", "score_iqm", "score_ci_low",
                  "score_ci_high", "reached_0.9", "steps_to_0.9_mean", "steps_to_0.9_ci_low", "steps_to_0.9_ci_high",
                  "late_drop_mean", "final_training_score_mean", "wall_hours_median"]


def _summary_row(task, variant, algo, groups):
    """One table row over the runs in groups (a list per task: stratified over tasks)."""
    all_runs = [r for g in groups for r in g]
    scores = [[r.score for r in g] for g in groups]
    flat = np.array([s for g in scores for s in g])
    lo, hi = stats.stratified_bootstrap_ci(scores)
    reached = [[r.steps_to_threshold for r in g if r.steps_to_threshold is not None] for g in groups]
    flat_reached = [s for g in reached for s in g]
    slo, shi = stats.stratified_bootstrap_ci(reached, statistic=np.mean) if flat_reached else (math.nan, math.nan)
    return {"task": task, "variant": variant, "algorithm": algo, "seeds": len(all_runs),
            "score_mean": float(flat.mean()), "score_std": float(flat.std(ddof=1)) if flat.size > 1 else 0.0,
            "score_iqm": stats.iqm(flat), "score_ci_low": lo, "score_ci_high": hi,
            "reached_0.9": f"{len(flat_reached)}/{len(all_runs)}",
            "steps_to_0.9_mean": float(np.mean(flat_reached)) if flat_reached else math.nan,
            "steps_to_0.9_ci_low": slo, "steps_to_0.9_ci_high": shi,
            "late_drop_mean": float(np.nanmean([r.late_drop for r in all_runs])),
            "final_training_score_mean": float(np.nanmean([r.final_training for r in all_runs])),
            "wall_hours_median": _nanmedian([r.wall_seconds / 3600 for r in all_runs])}


def _nanmedian(values):
    finite = [v for v in values if math.isfinite(v)]
    return float(np.median(finite)) if finite else math.nan


def summarize(results):
    """Rows per task x variant x algorithm, then per variant x algorithm over all tasks ('all',
    stratified by task), in the order the runs came."""
    rows = [_summary_row(t, v, a, [rs]) for (t, v, a), rs in group_by(results, "task", "variant", "algo").items()]
    tasks = list(dict.fromkeys(r.run.task for r in results))
    if len(tasks) > 1:
        for (v, a), rs in group_by(results, "variant", "algo").items():
            by_task = group_by(rs, "task")
            rows.append(_summary_row("all", v, a, [by_task[(t,)] for t in tasks if (t,) in by_task]))
    return rows


def _fmt(v, digits=3):
    if isinstance(v, str):
        return v
    if v is None or not math.isfinite(v):
        return "-"
    return f"{v:.{digits}f}"


def _steps(v):
    return "-" if v is None or not math.isfinite(v) else f"{v / 1e6:.2f}M"


def _hours(v):
    return "-" if not math.isfinite(v) else f"{v:.2f} h"


def write_tables(results, rows, out, compare):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(RUNS_COLUMNS)
        for r in results:
            w.writerow([r.run.task, r.run.variant, r.run.algo, r.run.seed, r.env_steps, r.policy, r.random,
                        r.expert, f"{r.score:.6f}", "" if r.steps_to_threshold is None else int(r.steps_to_threshold),
                        f"{r.late_drop:.6f}", f"{r.final_training:.6f}"] +
                       [_cell(r.final[c], ".6g") for c in FINAL_COLUMNS] + [_cell(r.wall_seconds, ".0f")])
    with open(os.path.join(out, CURVES), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CURVE_COLUMNS)
        for r in results:
            if r.curve is not None:
                w.writerows([r.run.task, r.run.variant, r.run.algo, r.run.seed, int(r.steps[i]), f"{r.curve[i]:.6g}"] +
                            [_cell(r.diagnostics[c][i], ".6g") if r.diagnostics else "" for c in DIAGNOSTIC_COLUMNS]
                            for i in r.kept_curve_indices())
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=SUMMARY_FIELDS)
        w.writeheader()
        for row in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()})
    lines = ["| task | variant | algorithm | seeds | score IQM [95% CI] | mean ± std | reached 0.9 | "
             "env steps to 0.9 [95% CI] | late drop | wall time per run (median) |",
             "|---|---|---|---:|---|---|---:|---|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['task']} | {r['variant']} | {r['algorithm']} | {r['seeds']} | "
                     f"{_fmt(r['score_iqm'])} [{_fmt(r['score_ci_low'])}, {_fmt(r['score_ci_high'])}] | "
                     f"{_fmt(r['score_mean'])} ± {_fmt(r['score_std'])} | {r['reached_0.9']} | "
                     f"{_steps(r['steps_to_0.9_mean'])} [{_steps(r['steps_to_0.9_ci_low'])}, "
                     f"{_steps(r['steps_to_0.9_ci_high'])}] | {_fmt(r['late_drop_mean'])} | "
                     f"{_hours(r['wall_hours_median'])} |")
    budgets = {key: max(r.env_steps for r in rs) for key, rs in group_by(results, "task", "variant", "algo").items()}
    lines += ["", *speedup_lines(rows, compare, budgets)]
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, DIAGNOSTICS), "w") as f:
        f.write("\n".join(diagnostics_lines(results)) + "\n")


def bellman_error_over_d_loss(d_loss, critic_loss):
    """f / D-loss, f = critic_loss / 2 the critics' Bellman error, which GAIL-VR's term off policy is
    vr_lambda times (docs/OFF_POLICY_VR.md); of numbers or arrays."""
    return critic_loss / 2 / d_loss


def _term_ratios(r):
    """A run's f / D-loss and vr_lambda * f / D-loss at its end (NaN where it has no replay critic
    and discriminator, or no vr_lambda of its own)."""
    d_loss, critic_loss = r.final["d_loss"], r.final["critic_loss"]
    if not (d_loss > 0 and critic_loss > 0):  # NaN too: an on-policy run, sac, or a run before critic_loss
        return math.nan, math.nan
    ratio = bellman_error_over_d_loss(d_loss, critic_loss)
    return ratio, r.run.params.get("vr_lambda", math.nan) * ratio


def diagnostics_lines(results):
    """The state the adversarial runs end in, per task, variant and algorithm, medians over seeds of
    runs.csv's final_ columns: the discriminator's saturation (D-loss, accuracies), the critic's
    advantage variance, and off policy the size of GAIL-VR's term beside the D-loss it is added to
    (docs/OFF_POLICY_VR.md). No rows, no table: a study without a discriminator."""
    lines = []
    for (task, variant, algo), rs in group_by(results, "task", "variant", "algo").items():
        if not any(r.final["d_loss"] > 0 for r in rs):
            continue
        med = {c: _nanmedian([r.final[c] for r in rs]) for c in
               ("d_loss", "disc_expert_accuracy", "disc_policy_accuracy", "advantage_variance")}
        ratio, term = (_nanmedian(column) for column in zip(*(_term_ratios(r) for r in rs)))
        lines.append(f"| {task} | {variant} | {algo} | {len(rs)} | {_fmt(med['d_loss'])} | "
                     f"{_fmt(med['disc_expert_accuracy'])} | {_fmt(med['disc_policy_accuracy'])} | "
                     f"{_fmt(med['advantage_variance'], 2)} | {_fmt(ratio, 2)} | {_fmt(term)} |")
    if not lines:
        return ["(no run with a discriminator)"]
    return ["| task | variant | algorithm | seeds | D-loss | expert accuracy | policy accuracy | "
            "advantage variance (off policy: Q - V) | f / D-loss | vr_lambda · f / D-loss |",
            "|---|---|---|---:|---:|---:|---:|---:|---:|---:|", *lines]


def speedup_lines(rows, compare, budgets):
    """Per task and (fast, slow) pair of (variant, algo): how many fewer env steps the fast one
    needs than the slow one to reach 0.9 (over the seeds that reach it); where the slow one reaches
    it on no seed, the ratio's lower bound, its budget (`budgets`: env steps per task, variant and
    algo) over the fast one's steps."""
    index = {(r["task"], r["variant"], r["algorithm"]): r for r in rows}
    tasks = list(dict.fromkeys(r["task"] for r in rows if r["task"] != "all"))
    out = []
    for fast, slow in compare:
        # Within one variant the algorithms name the pair, as "gail_vr ... gail (main)".
        if fast[0] == slow[0]:
            fast_name, slow_name, where = fast[1], slow[1], f" ({fast[0]})"
        else:
            fast_name, slow_name, where = "/".join(fast), "/".join(slow), ""
        for task in tasks:
            r, other = index.get((task, *fast)), index.get((task, *slow))
            if r is None or other is None:
                continue
            a, b = r["steps_to_0.9_mean"], other["steps_to_0.9_mean"]
            seeds = f"({r['reached_0.9']} vs {other['reached_0.9']} seeds reach it)"
            head = f"- {task}{where}: {fast_name} reaches 0.9 in {_steps(a)} env steps, {slow_name}"
            if math.isfinite(a) and math.isfinite(b):
                change = f"{100 * (1 - a / b):.0f}% fewer" if a <= b else f"{100 * (a / b - 1):.0f}% more"
                out.append(f"{head} in {_steps(b)}: {change}, a ratio of {b / a:.2f} {seeds}")
            elif math.isfinite(a):
                budget = budgets[(task, *slow)]
                out.append(f"{head} on no seed in its {_steps(budget)}: a ratio above {budget / a:.1f} {seeds}")
            else:
                out.append(f"- {task}{where}: 0.9 reached by {r['reached_0.9']} {fast_name} and "
                           f"{other['reached_0.9']} {slow_name} seeds: no step ratio")
    return out


PAGE = "README.md"
BEGIN = "<!-- written by `study`: everything up to the end mark is rewritten at each aggregate -->"
END = "<!-- end of what `study` writes; the verdict below is yours and is kept -->"


def study_question(study_file):
    """The study file's leading comment: what the study asks, in its author's words."""
    lines = []
    with open(study_file) as f:
        for line in f:
            if not line.startswith("#"):
                break
            lines.append(line[1:].strip())
    return " ".join(l for l in lines if l) or "(the study file has no leading comment saying what it asks)"


def _settings(runs, variants, results):
    tasks = sorted({r.task for r in runs})
    steps = {t: sorted({r.steps for r in runs if r.task == t}) for t in tasks}
    first = runs[0]
    lines = [f"- {len(runs)} runs ({len(results)} with a result): tasks {', '.join(tasks)}; "
             f"algorithms {', '.join(sorted({r.algo for r in runs}))}; "
             f"seeds {', '.join(str(s) for s in sorted({r.seed for r in runs}))}.",
             "- env steps per run: " + "; ".join(f"{t} {', '.join(f'{s:,}' for s in steps[t])}" for t in tasks) + ".",
             f"- {first.demos or 'all'} demonstration episodes, every {first.subsample}th pair, "
             f"{' or '.join(str(n) for n in sorted({r.num_envs for r in runs}))} envs per run (in-process "
             "train.launch, the shipped configs)."]
    for name, v in variants.items():
        if v:
            lines.append(f"- variant `{name}`: {v}")
    # Only what every run shares: the variants' own parameters are listed with them above.
    common = {k: v for k, v in first.params.items() if all(r.params.get(k, object()) == v for r in runs)}
    if common:
        lines.append("- parameters of every run: " + ", ".join(f"`{k}: {v}`" for k, v in common.items()))
    return lines


def write_page(out, name, study_file, command, runs, variants, results, figures, commit):
    """<out>/README.md, the study's page (question, command, settings and binaries, table, figures,
    verdict): what the runner knows is written between the two marks; the verdict after them is
    the author's and is kept. A page without the marks is hand-written and left alone. Returns
    the page's path, or None when it was left alone."""
    path = os.path.join(out, PAGE)
    verdict = "## Verdict\n\n(What the table says: to be written by the study's author.)\n"
    if os.path.exists(path):
        text = open(path).read()
        if BEGIN not in text or END not in text:
            return None
        verdict = text.split(END, 1)[1].lstrip("\n")
    summary = open(os.path.join(out, "summary.md")).read().rstrip("\n")
    body = [f"# Study `{name}`", "", BEGIN, "", "## Question", "", study_question(study_file), "",
            "## Command", "", "```", command, "```", "", "## Settings and binaries", "",
            *_settings(runs, variants, results), f"- binaries: gail_vr {commit}.", "",
            "## Results", "", "Files: [summary.md](summary.md), [summary.csv](summary.csv), [runs.csv](runs.csv).", "",
            summary, "", "## Diagnostics at the end", "",
            f"Medians over seeds of each run's medians over its last {FINAL_WINDOW} iterations "
            "([diagnostics.md](diagnostics.md), from runs.csv's final_ columns). f = critic_loss / 2 is the "
            "critics' Bellman error, which GAIL-VR's term off policy is vr_lambda times.", "",
            open(os.path.join(out, DIAGNOSTICS)).read().rstrip("\n"), "", "## Figures", ""]
    body += [f"![{os.path.basename(p)}]({os.path.relpath(p, out)})" for p in figures] or ["(none drawn)"]
    with open(path, "w") as f:
        f.write("\n".join(body + ["", END, "", verdict]))
    return path
