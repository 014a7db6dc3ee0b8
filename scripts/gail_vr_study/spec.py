"""A study file (config/studies/<name>.yaml) expanded into its runs.

    tasks: [hopper, reacher]
    algorithms: [gail, gail_vr]
    seeds: [1, 2, 3]         # or per task: {hopper: [1, 2, 3, 4, 5], default: [1, 2, 3]}
    demos: 4                 # demonstration episodes per run (the bag's first ones); 0: all
    demos_bag: build/demos_sampled/{task}.bag   # optional, relative to the package; default data/demos/{task}.bag
    budget: 1.0              # total_env_steps = budget x the task's own (config/tasks/<task>.yaml)
    steps: 1000000           # or none (the budget decides), or per task: {inverted_pendulum: 200000, default: 1000000}
    params: {}               # trainer parameters for every run (any of the YAML configs' keys); a
                             # variant's params merge into them section by section
    variants:                # optional; each overrides any of these but variants, subsample and compare
      few: {demos: 1}
      lam: {params: {vr_lambda: 0.01, vr_scale: paper}, algorithms: [gail_vr]}
    compare: [[lam/gail_vr, few/gail]]   # optional: FAST against SLOW (VARIANT/ALGO), steps to 0.9 per
                             # task in summary.md; default gail_vr against gail in every variant with both
    continues: small/main    # optional, or per task: a run goes on from the final checkpoint of its
                             # task, algorithm and seed in STUDY/VARIANT when that run is in the root,
                             # finished, at no larger a budget (off policy: bit for bit the longer run)

A run is (task, variant, algorithm, seed); its directory is <root>/<study>/<task>/<variant>/<algo>/<seed>.
Every option is checked (read_option) before any run is made, so a bad value is refused naming the
option, the file and the variant, not met later as a failed run.
"""

import glob
import math
import os
import yaml


def merged_params(common, own):
    """A variant's trainer parameters over the study's: sections (sac: {...}) merge key by key, so
    that a variant's sac: {hidden: ...} keeps the study's sac: {absorbing_entropy: ...}."""
    out = dict(common)
    for key, value in own.items():
        both = isinstance(value, dict) and isinstance(out.get(key), dict)
        out[key] = merged_params(out[key], value) if both else value
    return out


KEYS = {"tasks", "algorithms", "seeds", "demos", "demos_bag", "budget", "steps", "params", "variants", "subsample",
        "num_envs", "compare", "continues"}
VARIANT_KEYS = {"demos", "demos_bag", "budget", "steps", "params", "tasks", "algorithms", "seeds", "num_envs",
                "continues"}
DEFAULTS = {"demos": 4, "budget": 1.0, "demos_bag": None, "steps": None, "params": {}, "subsample": 20, "num_envs": 8,
            "continues": None}


class StudyError(Exception):
    pass


def run_key(task, variant, algo, seed):
    """A run's name, TASK/VARIANT/ALGO/SEED: what --only matches and runs.csv rows are merged by."""
    return f"{task}/{variant}/{algo}/{seed}"


class Run:
    def __init__(self, study, task, variant, algo, seed, demos, steps, params, subsample, num_envs, demos_bag=None,
                 continues=None):
        self.study, self.task, self.variant, self.algo, self.seed = study, task, variant, algo, seed
        self.demos, self.steps, self.params = demos, steps, params
        self.subsample, self.num_envs = subsample, num_envs
        self.demos_bag = demos_bag  # an absolute path, or None: train.launch's default bag
        self.continues = continues  # (study, variant) of the shorter run this one may go on from, or None

    @property
    def key(self):
        return run_key(self.task, self.variant, self.algo, self.seed)

    def directory(self, root):
        return os.path.join(root, self.study, self.task, self.variant, self.algo, str(self.seed))


def known(package_dir, kind):
    """The names train.launch finds a file for: config/tasks/*.yaml or config/algorithms/*.yaml."""
    return sorted(os.path.splitext(os.path.basename(p))[0]
                  for p in glob.glob(os.path.join(package_dir, "config", kind, "*.yaml")))


def _is_int(value, minimum):
    # YAML's true/false are Python ints: a boolean is never a count or a seed.
    return isinstance(value, int) and not isinstance(value, bool) and value >= minimum


def read_option(key, value, source, package_dir):
    """The value of study option `key` as the runs use it, or a StudyError naming the option, where
    it was set (`source`: the file, and the variant) and what it must be."""
    def bad(expected):
        raise StudyError(f"{source}: {key} must be {expected}, got {value!r}")

    if key in ("tasks", "algorithms"):
        kind = key[:-1]
        names = [value] if isinstance(value, str) else value
        if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
            bad(f"one {kind} name or a non-empty list of them")
        names_known = known(package_dir, key)
        for n in names:
            if n not in names_known:
                raise StudyError(f"{source}: {key}: unknown {kind} '{n}' (known: {', '.join(names_known)})")
        if key == "algorithms" and "ppo" in names:
            raise StudyError(f"{source}: algorithms: a study compares imitation algorithms; ppo has no "
                             "demonstrations to score against (train experts with train_expert)")
        return names
    if key in ("seeds", "steps", "continues") and isinstance(value, dict):  # per task, 'default' for the others
        tasks = known(package_dir, "tasks")
        for task, per_task in value.items():
            if task != "default" and task not in tasks:
                raise StudyError(f"{source}: {key}: '{task}' is neither a task nor 'default'")
            if isinstance(per_task, dict):
                bad("a value per task, not a nested mapping")
        return {task: read_option(key, per_task, f"{source}: {key} of '{task}'", package_dir)
                for task, per_task in value.items()}
    if key == "seeds":
        seeds = value if isinstance(value, list) else [value]
        if not seeds or not all(_is_int(s, 0) for s in seeds):
            bad("a non-negative integer, a non-empty list of them or a mapping of tasks to such lists")
        return seeds
    if key in ("demos", "subsample", "num_envs", "steps"):
        minimum = 0 if key == "demos" else 1
        if key == "steps" and value is None:
            return None  # the budget decides
        if not _is_int(value, minimum):
            bad(f"an integer >= {minimum}")
        return value
    if key == "budget":
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < math.inf:
            bad("a positive number (the share of each task's total_env_steps)")
        return float(value)
    if key == "demos_bag":
        if value is not None and (not isinstance(value, str) or not value.endswith(".bag")):
            bad("a .bag path (with {task} for the task)")
        return value
    if key == "params":
        if value is None:
            return {}
        if not isinstance(value, dict) or not all(isinstance(k, str) for k in value):
            bad("a mapping of trainer parameter names to values")
        return value
    if key == "continues":
        parts = value.split("/") if isinstance(value, str) else []
        if value is not None and (len(parts) != 2 or not all(parts) or any(p in (".", "..") for p in parts)):
            bad("STUDY/VARIANT, or a mapping of tasks to such names")
        return tuple(parts) if value is not None else None
    if key == "compare":
        pairs = value if isinstance(value, list) else [None]
        if not all(isinstance(p, list) and len(p) == 2 and all(isinstance(x, str) and x.count("/") == 1 for x in p)
                   for p in pairs):
            bad("a list of [FAST, SLOW] pairs, each VARIANT/ALGO")
        return [tuple(tuple(x.split("/")) for x in p) for p in pairs]
    raise StudyError(f"{source}: unknown key '{key}'")


def _read_options(doc, allowed, source, package_dir):
    unknown = set(doc) - allowed
    if unknown:
        raise StudyError(f"{source}: unknown key(s) {sorted(map(str, unknown))} (expected some of {sorted(allowed)})")
    return {k: read_option(k, v, source, package_dir) for k, v in doc.items() if k != "variants"}


def _task_budget(package_dir, task):
    path = os.path.join(package_dir, "config", "tasks", f"{task}.yaml")
    with open(path) as f:
        steps = (yaml.safe_load(f) or {}).get("total_env_steps")
    if not isinstance(steps, (int, float)) or steps <= 0:
        raise StudyError(f"{path}: total_env_steps missing or not positive")
    return int(steps)


def replay_algorithms(package_dir):
    """The algorithms of the replay loop (a `replay` section in config/algorithms/<algo>.yaml): no
    schedule over their budget, so a shorter run of one is the beginning of a longer one."""
    names = []
    for algo in known(package_dir, "algorithms"):
        with open(os.path.join(package_dir, "config", "algorithms", f"{algo}.yaml")) as f:
            if "replay" in (yaml.safe_load(f) or {}):
                names.append(algo)
    return names


def _of_task(value, task, key, source):
    """A per-task option's value for `task` (its own, else 'default'), or the option itself."""
    if not isinstance(value, dict):
        return value
    if task not in value and "default" not in value:
        raise StudyError(f"{source}: {key} names neither '{task}' nor 'default'")
    return value.get(task, value.get("default"))


def load(path, package_dir):
    """The study's name, its runs in a fixed order (task, variant, algorithm, seed), its variants'
    overrides, and the (variant, algo) pairs whose steps to 0.9 it compares, fast against slow."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, ValueError, yaml.YAMLError) as e:  # ValueError: not UTF-8
        raise StudyError(f"cannot read study file {path}: {e}")
    if not isinstance(doc, dict):
        raise StudyError(f"{path}: a study file is a mapping (tasks, algorithms, seeds, ...)")
    top = dict(DEFAULTS, **_read_options(doc, KEYS, path, package_dir))
    name = os.path.splitext(os.path.basename(path))[0]
    for required in ("tasks", "algorithms", "seeds"):
        if required not in doc:
            raise StudyError(f"{path}: '{required}' is required")
    variants = doc.get("variants") or {"default": {}}
    if not isinstance(variants, dict):
        raise StudyError(f"{path}: variants must map variant names to overrides, got {variants!r}")
    runs, replay = [], None
    for vname, v in variants.items():
        v = v or {}
        source = f"{path}: variant '{vname}'" if "variants" in doc else path
        if not isinstance(v, dict):
            raise StudyError(f"{source}: overrides must be a mapping of {sorted(VARIANT_KEYS)}, got {v!r}")
        if not isinstance(vname, (str, int)) or isinstance(vname, bool) or "/" in str(vname) or \
                str(vname) in ("", ".", ".."):
            raise StudyError(f"{source}: a variant name must be a plain directory name")
        opt = dict(top, **_read_options(v, VARIANT_KEYS, source, package_dir))
        opt["params"] = merged_params(top["params"], opt["params"])
        for task in opt["tasks"]:
            bag = os.path.join(package_dir, opt["demos_bag"].replace("{task}", task)) if opt["demos_bag"] else None
            steps = _of_task(opt["steps"], task, "steps", source)
            if steps is None:
                steps = int(round(opt["budget"] * _task_budget(package_dir, task)))
                if steps < 1:
                    raise StudyError(f"{source}: budget {opt['budget']!r} leaves {task} no env step")
            seeds = _of_task(opt["seeds"], task, "seeds", source)
            continues = _of_task(opt["continues"], task, "continues", source)
            if continues:
                replay = replay or replay_algorithms(package_dir)  # read once, where a variant continues
                on_policy = [a for a in opt["algorithms"] if a not in replay]
                if on_policy:
                    raise StudyError(f"{source}: continues: not for {', '.join(on_policy)} (on policy, the learning "
                                     f"rates anneal over the budget: a shorter run is not the beginning of a longer "
                                     f"one); the replay loop's algorithms continue: {', '.join(replay)}")
            for algo in opt["algorithms"]:
                for seed in seeds:
                    runs.append(Run(name, task, str(vname), algo, seed, opt["demos"], steps, opt["params"],
                                    opt["subsample"], opt["num_envs"], bag, continues))
    have = {(r.variant, r.algo) for r in runs}
    if "compare" not in top:
        return name, runs, variants, [((v, "gail_vr"), (v, "gail")) for v in map(str, variants)
                                      if {(v, "gail_vr"), (v, "gail")} <= have]
    for side in (x for pair in top["compare"] for x in pair):
        if side not in have:
            raise StudyError(f"{path}: compare: no run is {'/'.join(side)} (runs are VARIANT/ALGO: "
                             f"{', '.join(sorted('/'.join(h) for h in have))})")
    return name, runs, variants, top["compare"]
