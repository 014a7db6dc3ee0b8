"""A study file (config/studies/<name>.yaml) expanded into its runs.

    tasks: [hopper, reacher]
    algorithms: [gail, gail_vr]
    seeds: [1, 2, 3]         # or per task: {hopper: [1, 2, 3, 4, 5], default: [1, 2, 3]}
    demos: 4                 # demonstration episodes per run (the bag's first ones); 0: all
    demos_bag: build/demos_sampled/{task}.bag   # optional, relative to the package; default data/demos/{task}.bag
    budget: 1.0              # total_env_steps = budget x the task's own (config/tasks/<task>.yaml)
    params: {}               # trainer parameters for every run (any of the YAML configs' keys)
    variants:                # optional; each overrides demos, demos_bag, budget, steps, params, tasks, algorithms
      few: {demos: 1}
      lam: {params: {vr_lambda: 0.01, vr_scale: paper}, algorithms: [gail_vr]}

A run is (task, variant, algorithm, seed); its directory is <root>/<study>/<task>/<variant>/<algo>/<seed>.
"""

import os
import yaml

KEYS = {"tasks", "algorithms", "seeds", "demos", "demos_bag", "budget", "steps", "params", "variants", "subsample",
        "num_envs"}
VARIANT_KEYS = {"demos", "demos_bag", "budget", "steps", "params", "tasks", "algorithms", "seeds"}


class StudyError(Exception):
    pass


def run_key(task, variant, algo, seed):
    """A run's name, TASK/VARIANT/ALGO/SEED: what --only matches and runs.csv rows are merged by."""
    return f"{task}/{variant}/{algo}/{seed}"


class Run:
    def __init__(self, study, task, variant, algo, seed, demos, steps, params, subsample, num_envs, demos_bag=None):
        self.study, self.task, self.variant, self.algo, self.seed = study, task, variant, algo, seed
        self.demos, self.steps, self.params = demos, steps, params
        self.subsample, self.num_envs = subsample, num_envs
        self.demos_bag = demos_bag  # an absolute path, or None: train.launch's default bag

    @property
    def key(self):
        return run_key(self.task, self.variant, self.algo, self.seed)

    def directory(self, root):
        return os.path.join(root, self.study, self.task, self.variant, self.algo, str(self.seed))


def _list(value, what, source):
    if isinstance(value, (str, int)):
        value = [value]
    if not isinstance(value, list) or not value:
        raise StudyError(f"{source}: '{what}' must be a non-empty list")
    return value


def _task_budget(package_dir, task):
    path = os.path.join(package_dir, "config", "tasks", f"{task}.yaml")
    if not os.path.exists(path):
        raise StudyError(f"unknown task '{task}': no {path}")
    with open(path) as f:
        steps = (yaml.safe_load(f) or {}).get("total_env_steps")
    if not isinstance(steps, (int, float)) or steps <= 0:
        raise StudyError(f"{path}: total_env_steps missing or not positive")
    return int(steps)


def load(path, package_dir):
    """The study's name and its runs, in a fixed order (task, variant, algorithm, seed)."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise StudyError(f"cannot read study file {path}: {e}")
    if not isinstance(doc, dict):
        raise StudyError(f"{path}: a study file is a mapping (tasks, algorithms, seeds, ...)")
    unknown = set(doc) - KEYS
    if unknown:
        raise StudyError(f"{path}: unknown key(s) {sorted(unknown)} (expected some of {sorted(KEYS)})")
    name = os.path.splitext(os.path.basename(path))[0]
    for required in ("tasks", "algorithms", "seeds"):
        if required not in doc:
            raise StudyError(f"{path}: '{required}' is required")
    variants = doc.get("variants") or {"default": {}}
    if not isinstance(variants, dict):
        raise StudyError(f"{path}: 'variants' must map names to overrides")
    runs = []
    for vname, v in variants.items():
        v = v or {}
        source = f"{path}: variant '{vname}'"
        if not isinstance(v, dict) or set(v) - VARIANT_KEYS:
            raise StudyError(f"{source}: overrides must be a mapping of {sorted(VARIANT_KEYS)}")
        if "/" in str(vname) or str(vname) in ("", ".", ".."):
            raise StudyError(f"{source}: a variant name must be a plain directory name")
        tasks = _list(v.get("tasks", doc["tasks"]), "tasks", source)
        algos = _list(v.get("algorithms", doc["algorithms"]), "algorithms", source)
        seeds_of = v.get("seeds", doc["seeds"])
        params = dict(doc.get("params") or {})
        params.update(v.get("params") or {})
        demos = int(v.get("demos", doc.get("demos", 4)))
        budget = float(v.get("budget", doc.get("budget", 1.0)))
        if demos < 0 or budget <= 0:
            raise StudyError(f"{source}: demos must be >= 0 and budget > 0")
        bag_pattern = v.get("demos_bag", doc.get("demos_bag"))
        if bag_pattern is not None and (not isinstance(bag_pattern, str) or not bag_pattern.endswith(".bag")):
            raise StudyError(f"{source}: demos_bag must be a .bag path (with {{task}} for the task), got {bag_pattern!r}")
        for task in tasks:
            bag = os.path.join(package_dir, bag_pattern.replace("{task}", task)) if bag_pattern else None
            steps = v.get("steps", doc.get("steps"))
            steps = int(steps) if steps is not None else int(round(budget * _task_budget(package_dir, task)))
            seeds = seeds_of
            if isinstance(seeds_of, dict):
                if task not in seeds_of and "default" not in seeds_of:
                    raise StudyError(f"{source}: seeds names neither '{task}' nor 'default'")
                seeds = seeds_of.get(task, seeds_of.get("default"))
            seeds = _list(seeds, "seeds", source)
            for algo in algos:
                if not os.path.exists(os.path.join(package_dir, "config", "algorithms", f"{algo}.yaml")):
                    raise StudyError(f"{source}: unknown algorithm '{algo}'")
                if algo == "ppo":
                    raise StudyError(f"{source}: a study compares imitation algorithms; ppo has no demonstrations "
                                     "to score against (train experts with train_expert)")
                for seed in seeds:
                    if not isinstance(seed, int) or seed < 0:
                        raise StudyError(f"{source}: seeds must be non-negative integers, got {seed!r}")
                    runs.append(Run(name, task, str(vname), algo, seed, demos, steps, params,
                                    int(doc.get("subsample", 20)), int(doc.get("num_envs", 8)), bag))
    return name, runs, variants
