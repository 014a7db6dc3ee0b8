"""Runs one study run: train.launch with the simulation in-process, under its own ROS master on a
free loopback port (so that parallel runs never share a graph), in the run's directory."""

import json
import os
import re
import shutil
import socket
import subprocess
import time

import rospkg
import yaml


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def ros_env(port, log_dir):
    """This process's environment for a ROS graph of its own: a master on the loopback port."""
    return dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1",
                ROS_HOSTNAME="127.0.0.1", ROS_LOG_DIR=str(log_dir))


RESULT_HEADER = re.compile(r"task (\S+), algorithm (\S+), seed (\d+), (\d+) env steps")


def is_done(run, root):
    """Whether the run's directory holds its result: a result.txt whose first line names this
    run's task, algorithm and seed and at least its env steps (another run's, copied or left
    there, is not this one's)."""
    path = os.path.join(run.directory(root), "result.txt")
    if not os.path.exists(path):
        return False
    with open(path) as f:
        m = RESULT_HEADER.match(f.readline())
    return bool(m) and (m.group(1), m.group(2), int(m.group(3))) == (run.task, run.algo, run.seed) \
        and int(m.group(4)) >= run.steps


def train_script():
    """scripts/train of the gail_vr package on the ROS package path: the source tree from a devel
    space, share/gail_vr from an install space (where this module is a copy, away from the scripts)."""
    return os.path.join(rospkg.RosPack().get_path("gail_vr"), "scripts", "train")


def launch_command(run, out, threads, port):
    # scripts/train: train.launch, exiting with the trainer's status (roslaunch's own is 0 either way).
    return [train_script(), "-p", str(port),
            f"task:={run.task}", f"algo:={run.algo}", f"seed:={run.seed}", "sim_mode:=in_process",
            f"num_trajectories:={run.demos}", f"subsample:={run.subsample}", f"num_envs:={run.num_envs}",
            f"num_threads:={threads}", f"total_env_steps:={run.steps}", f"output_dir:={out}",
            f"params:={os.path.join(out, 'params.yaml')}"] + ([f"demos:={run.demos_bag}"] if run.demos_bag else [])


def identity(run):
    """What makes a run this run: a directory whose interrupted session recorded the same may be
    resumed; any other is cleared."""
    return {"task": run.task, "variant": run.variant, "algorithm": run.algo, "seed": run.seed, "demos": run.demos,
            "demos_bag": run.demos_bag, "subsample": run.subsample, "num_envs": run.num_envs,
            "total_env_steps": run.steps, "params": run.params}


ATTEMPTS = "attempts.json"  # the run's identity and each session's wall seconds, written as they start and end


def resumable_attempts(run, out):
    """The earlier sessions of an interrupted run of this identity that left a checkpoint to go on
    from, or None (no directory, a finished run whose result is gone, another run, no checkpoint)."""
    try:
        with open(os.path.join(out, ATTEMPTS)) as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    if record.get("identity") != identity(run) or os.path.exists(os.path.join(out, "run.json")) \
            or not os.path.isfile(os.path.join(out, "checkpoint.ck")):
        return None
    return record["attempts"]


def continued_run(run, root):
    """The directory and sessions of the finished run that this one goes on from (the study file's
    `continues`): the same task, algorithm, seed, demonstrations and envs at a budget no larger,
    with its final checkpoint; or None. Its parameters are the trainer's to compare: a resume with
    other learning parameters is refused, naming them."""
    if run.continues is None:
        return None
    study, variant = run.continues
    src = os.path.join(root, study, run.task, variant, run.algo, str(run.seed))
    try:
        with open(os.path.join(src, ATTEMPTS)) as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    theirs, ours = record.get("identity") or {}, identity(run)
    same = all(theirs.get(k) == v for k, v in ours.items() if k not in ("variant", "params", "total_env_steps"))
    finished = os.path.exists(os.path.join(src, "run.json")) and os.path.isfile(os.path.join(src, "checkpoint.ck"))
    shorter = isinstance(theirs.get("total_env_steps"), int) and theirs["total_env_steps"] <= run.steps
    if not (same and finished and shorter):
        return None
    return src, record["attempts"]


def write_attempts(run, out, attempts):
    tmp = os.path.join(out, ATTEMPTS + ".tmp")
    with open(tmp, "w") as f:
        json.dump({"identity": identity(run), "attempts": attempts}, f, indent=1)
    os.replace(tmp, os.path.join(out, ATTEMPTS))


def execute(run, root, threads):
    """Trains the run and returns its wall seconds (over every session it took). A run interrupted
    after a checkpoint (a killed study, a machine gone) resumes from it, bit for bit the run it
    would have been; any other directory of the run is cleared and the run starts afresh. Raises
    RuntimeError naming the log when no result was written."""
    out = run.directory(root)
    if run.demos_bag and not os.path.isfile(run.demos_bag):
        raise RuntimeError(f"run {run.key}: its demonstrations {run.demos_bag} do not exist")
    attempts = resumable_attempts(run, out)
    resume, continued = attempts is not None, None
    if resume:
        # The session that was interrupted recorded no end: its time counts to its last checkpoint
        # (what it ran past it is run again).
        last = attempts[-1]
        if last["wall_seconds"] is None:
            last["wall_seconds"] = max(0.0, os.path.getmtime(os.path.join(out, "checkpoint.ck")) - last["started"])
            last["interrupted"] = True
    else:
        attempts = []
        if os.path.isdir(out):
            shutil.rmtree(out)
        os.makedirs(out)
        params = dict(run.params)
        params.setdefault("plots", False)  # the study draws its own figures
        with open(os.path.join(out, "params.yaml"), "w") as f:
            yaml.safe_dump(params, f)
        source = continued_run(run, root)
        if source:
            # Copies, not links: the session appends to progress.csv and train.log in place.
            continued, their_attempts = source
            for name in ("checkpoint.ck", "progress.csv", "train.log"):
                shutil.copy2(os.path.join(continued, name), os.path.join(out, name))
            attempts = [dict(a, run=continued) for a in their_attempts]  # its sessions are this run's first ones
            resume = True
    port = free_port()
    env = ros_env(port, os.path.join(out, "ros_log"))
    cmd = launch_command(run, out, threads, port) + (["resume:=true"] if resume else [])
    attempts.append({"resumed": resume, "started": time.time(), "wall_seconds": None})
    write_attempts(run, out, attempts)
    start = time.monotonic()
    log_path = os.path.join(out, "train.log")
    with open(log_path, "a" if resume else "w") as log:
        if resume:
            origin = f"the final checkpoint of {continued}" if continued else "its checkpoint"
            log.write(f"\n==== study: session {len(attempts)} of this run, resumed from {origin} ====\n")
            log.flush()
        code = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env).returncode
    attempts[-1]["wall_seconds"] = time.monotonic() - start
    write_attempts(run, out, attempts)
    if code != 0:
        hint = (f"; it went on from {continued} (the study file's continues): the log says what differs" if continued
                else f"; delete {out} to start the run afresh" if resume else "")
        raise RuntimeError(f"run {run.key} failed: the session exited with status {code} (see {log_path}{hint})")
    if not os.path.exists(os.path.join(out, "result.txt")):
        raise RuntimeError(f"run {run.key} ended without a result (see {log_path})")
    seconds = sum(a["wall_seconds"] or 0.0 for a in attempts)
    with open(os.path.join(out, "run.json"), "w") as f:
        json.dump({"task": run.task, "variant": run.variant, "algorithm": run.algo, "seed": run.seed,
                   "demos": run.demos, "demos_bag": run.demos_bag, "total_env_steps": run.steps, "params": run.params,
                   "threads": threads, "wall_seconds": seconds, "sessions": len(attempts), "command": cmd}, f, indent=1)
    return seconds
