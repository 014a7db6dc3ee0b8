"""The study file reader against mutated study files: every mutation of a valid file's structure
(a value replaced by one of another type or an extreme, a key dropped, renamed or added, a list
emptied or nested) either loads or is refused with a StudyError, never another exception."""
import os
import random
import sys

import yaml

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from gail_vr_study import spec

VALID = {
    "tasks": ["hopper", "reacher"], "algorithms": ["gail", "gail_vr"], "seeds": {"hopper": [1, 2], "default": [3]},
    "demos": 4, "budget": 0.5, "params": {"vr_lambda": 0.1}, "subsample": 20, "num_envs": 8,
    "variants": {"few": {"demos": 1, "algorithms": ["gail"]}, "long": {"steps": 4096, "tasks": ["hopper"]}},
}
ODD_VALUES = [None, True, False, 0, -1, 1.5, float("nan"), float("inf"), 2 ** 70, "", "four", "{task}", [], [1, 2],
              [True], [[1]], {}, {"a": 1}, {"default": []}, "hopper", ["nope"]]


def mutate(doc, rng):
    """One structural change somewhere in doc (a dict tree), in place."""
    node = doc
    while isinstance(node, dict) and node and rng.random() < 0.5:
        key = rng.choice(list(node))
        if not isinstance(node[key], dict):
            break
        node = node[key]
    if not isinstance(node, dict) or not node:
        return
    key = rng.choice(list(node))
    kind = rng.randrange(5)
    if kind == 0:
        node[key] = rng.choice(ODD_VALUES)
    elif kind == 1:
        del node[key]
    elif kind == 2:
        node[key + "x"] = node.pop(key)
    elif kind == 3:
        node[rng.choice(["extra", "seeds", "variants", "budget"])] = rng.choice(ODD_VALUES)
    elif isinstance(node[key], list):
        node[key] = [] if rng.random() < 0.5 else [node[key]]


def test_mutated_study_files_load_or_are_refused_with_a_study_error(tmp_path):
    rng = random.Random(2026)
    path = tmp_path / "fuzz.yaml"
    outcomes = {"loaded": 0, "refused": 0}
    for trial in range(400):
        doc = yaml.safe_load(yaml.safe_dump(VALID))
        for _ in range(rng.randint(1, 3)):
            mutate(doc, rng)
        path.write_text(yaml.safe_dump(doc))
        try:
            _, runs, _, _ = spec.load(str(path), package_dir)
            outcomes["loaded"] += 1
            for r in runs:  # what a loaded file expands into is a valid run
                assert isinstance(r.seed, int) and not isinstance(r.seed, bool) and r.seed >= 0, doc
                assert isinstance(r.steps, int) and r.steps >= 1, doc
                assert r.task in spec.known(package_dir, "tasks") and r.algo in spec.known(package_dir, "algorithms")
        except spec.StudyError as e:
            assert "fuzz.yaml" in str(e), e  # names the file
            outcomes["refused"] += 1
    assert outcomes["loaded"] + outcomes["refused"] == 400
    assert outcomes["refused"] > 100 and outcomes["loaded"] > 20, outcomes
