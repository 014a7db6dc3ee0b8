"""The study file's options are checked before any run starts: a bad value is refused by the `study`
command (exit 2, no traceback) naming the option, the file, the variant and what the option must be."""

import os
import subprocess
import sys

import pytest

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
from gail_vr_study import spec

STUDY = os.path.join(package_dir, "scripts", "study")
BASE = "tasks: [inverted_pendulum]\nalgorithms: [gail]\nseeds: [1]\n"
TASKS = "ant, half_cheetah, hopper, inverted_double_pendulum, inverted_pendulum, reacher, swimmer, urdf, walker2d"

# (study file text, the message after "<file>: ")
REFUSED = [
    (BASE + "demos: four\n", "demos must be an integer >= 0, got 'four'"),
    (BASE + "params: [1, 2]\n", "params must be a mapping of trainer parameter names to values, got [1, 2]"),
    (BASE + "steps: 0\n", "steps must be an integer >= 1, got 0"),
    ("tasks: [inverted_pendulum, cheetah]\nalgorithms: [gail]\nseeds: [1]\n",
     f"tasks: unknown task 'cheetah' (known: {TASKS})"),
    (BASE + "num_envs: 0\n", "num_envs must be an integer >= 1, got 0"),
    ("tasks: [inverted_pendulum]\nalgorithms: [gail]\nseeds: [true]\n",
     "seeds must be a non-negative integer, a non-empty list of them or a mapping of tasks to such lists, "
     "got [True]"),
    (BASE + "steps: {hopper: 1000}\n", "steps names neither 'inverted_pendulum' nor 'default'"),
    (BASE + "steps: {hoper: 1000, default: 5}\n", "steps: 'hoper' is neither a task nor 'default'"),
    (BASE + "steps: {default: 0}\n", "steps of 'default': steps must be an integer >= 1, got 0"),
    (BASE + "continues: dac_small\n", "continues must be STUDY/VARIANT, or a mapping of tasks to such names, "
                                      "got 'dac_small'"),
    (BASE + "continues: small/main\n", "continues: not for gail (on policy, the learning rates anneal over the "
                                       "budget: a shorter run is not the beginning of a longer one); the replay "
                                       "loop's algorithms continue: dac, mgail_replay, sac, td3"),
    (BASE + "compare: [[default/gail]]\n", "compare must be a list of [FAST, SLOW] pairs, each VARIANT/ALGO, "
                                           "got [['default/gail']]"),
    (BASE + "compare: [[default/gail_vr, default/gail]]\n",
     "compare: no run is default/gail_vr (runs are VARIANT/ALGO: default/gail)"),
]


@pytest.mark.parametrize("text,message", REFUSED, ids=["demos", "params", "steps", "task", "num_envs", "seeds",
                                                        "steps_of_no_task", "steps_of_unknown_task",
                                                        "steps_per_task", "continues", "continues_on_policy",
                                                        "compare_pair", "compare_no_run"])
def test_the_study_command_refuses_a_bad_option_before_any_run(tmp_path, text, message):
    study = tmp_path / "bad.yaml"
    study.write_text(text)
    root = tmp_path / "root"
    r = subprocess.run([sys.executable, STUDY, str(study), "--root", str(root)], capture_output=True, text=True,
                       timeout=60)
    assert (r.returncode, r.stderr) == (2, f"study: {study}: {message}\n"), r.stdout + r.stderr
    assert not root.exists()  # no run was made


@pytest.mark.parametrize("overrides,message", [
    ("{demos: -1}", "demos must be an integer >= 0, got -1"),
    ("{steps: 1.5}", "steps must be an integer >= 1, got 1.5"),
    ("{budget: true}", "budget must be a positive number (the share of each task's total_env_steps), got True"),
    ("{budget: 1.0e-9}", "budget 1e-09 leaves inverted_pendulum no env step"),
    ("{seeds: {inverted_pendulum: [1, x]}}",
     "seeds of 'inverted_pendulum': seeds must be a non-negative integer, a non-empty list of them or a mapping "
     "of tasks to such lists, got [1, 'x']"),
    ("{seeds: {pendulum: [1]}}", "seeds: 'pendulum' is neither a task nor 'default'"),
    ("{algorithms: [gail, ppo]}", "algorithms: a study compares imitation algorithms; ppo has no demonstrations "
                                  "to score against (train experts with train_expert)"),
    ("{algorithms: []}", "algorithms must be one algorithm name or a non-empty list of them, got []"),
    ("{demos_bag: 3}", "demos_bag must be a .bag path (with {task} for the task), got 3"),
    ("{subsample: 4}", "unknown key(s) ['subsample'] (expected some of ['algorithms', 'budget', 'continues', 'demos', "
                       "'demos_bag', 'num_envs', 'params', 'seeds', 'steps', 'tasks'])"),
    ("{num_envs: 0}", "num_envs must be an integer >= 1, got 0"),
])
def test_an_option_inside_a_variant_is_refused_naming_the_variant(tmp_path, overrides, message):
    study = tmp_path / "v.yaml"
    study.write_text(BASE + f"variants:\n  main: {{}}\n  few: {overrides}\n")
    with pytest.raises(spec.StudyError) as e:
        spec.load(str(study), package_dir)
    assert str(e.value) == f"{study}: variant 'few': {message}"


def test_top_level_options_of_other_types_are_refused(tmp_path):
    study = tmp_path / "s.yaml"
    for extra, message in [("subsample: 0\n", "subsample must be an integer >= 1, got 0"),
                           ("demos: true\n", "demos must be an integer >= 0, got True"),
                           ("budget: -2\n", "budget must be a positive number (the share of each task's "
                                            "total_env_steps), got -2"),
                           ("params: {1: 2}\n", "params must be a mapping of trainer parameter names to values, "
                                                "got {1: 2}")]:
        study.write_text(BASE + extra)
        with pytest.raises(spec.StudyError) as e:
            spec.load(str(study), package_dir)
        assert str(e.value) == f"{study}: {message}"


def test_good_values_still_expand(tmp_path):
    study = tmp_path / "ok.yaml"
    study.write_text("tasks: inverted_pendulum\nalgorithms: [gail, gail_vr]\nseeds: {default: [0, 2]}\n"
                     "demos: 0\nsubsample: 1\nnum_envs: 2\nbudget: 2\nparams:\n"
                     "variants:\n  a: {steps: 4096, params: {vr_lambda: 1}}\n  b:\n")
    _, runs, _, compare = spec.load(str(study), package_dir)
    assert [r.key for r in runs] == [f"inverted_pendulum/{v}/{a}/{s}" for v in "ab" for a in ("gail", "gail_vr")
                                     for s in (0, 2)]
    assert compare == [(("a", "gail_vr"), ("a", "gail")), (("b", "gail_vr"), ("b", "gail"))]  # within each variant
    study.write_text(study.read_text() + "compare: [[a/gail_vr, b/gail]]\n")
    assert spec.load(str(study), package_dir)[3] == [(("a", "gail_vr"), ("b", "gail"))]
    a, b = runs[0], runs[-1]
    assert (a.steps, a.params, a.demos, a.subsample, a.num_envs) == (4096, {"vr_lambda": 1}, 0, 1, 2)
    assert (b.steps, b.params) == (2 * 200000, {})


def test_variant_params_merge_into_the_studys_section_by_section(tmp_path):
    study = tmp_path / "sections.yaml"
    study.write_text(BASE + "params: {vr_lambda: 0.1, sac: {absorbing_entropy: zero, tau: 0.01}}\n"
                     "variants:\n  small: {params: {sac: {hidden: [64, 64], tau: 0.02}}}\n  plain:\n")
    small, plain = spec.load(str(study), package_dir)[1]
    assert small.params == {"vr_lambda": 0.1, "sac": {"absorbing_entropy": "zero", "tau": 0.02, "hidden": [64, 64]}}
    assert plain.params == {"vr_lambda": 0.1, "sac": {"absorbing_entropy": "zero", "tau": 0.01}}
