#!/usr/bin/env python3
"""Which starts a policy falls on, and what its discriminator pays there: the figures of the
verdict's inverted_double_pendulum paragraph (a task with one actuator).
  record_demonstrations --policy data/experts/<task>.ck --episodes 50 --output expert.bag
  record_demonstrations --policy <run dir>/checkpoint.ck --episodes 50 --output run.bag
  python3 start_failures.py expert.bag <run dir>/checkpoint.ck run.bag
Both bags must start from the same resets (the same --seed, mean actions). Printed: the episodes
the run's policy ends before the expert does, their rank among the starts by the size of the
expert's first action, a least-squares linear fit of each one's actions on the observation over
the first FIRST_STEPS steps, and, along each failed episode, the run's discriminator logit (dac's
reward) of the policy's action against the expert's linear fit at the same state, and for a SAC
learner its critics' min Q of both (what the actor climbs). Last, at steps
PROBE_STEPS of every episode, the action the discriminator pays most for (on a grid over the
action range; [-1, 1] for a policy that is not squashed) against the expert's and the policy's, and
for a SAC learner the range of its critics' min Q over that grid. The
fit stands for the expert only where its R^2 is 1 (a linear, LQR expert). Any run's checkpoint:
dac's, or an on-policy one's (its discriminator on the normalized observations)."""
import sys

import numpy as np
import rosbag

from absorbing_reward import load_critic, load_discriminator, read_checkpoint

FIRST_STEPS = 10
PROBE_STEPS = (0, 2, 5, 200)
GRID = 401


def episodes(bag_path):
    """episode -> (observations, actions), one row per step."""
    steps = {}
    for _, m, _ in rosbag.Bag(bag_path).read_messages(topics=["/expert/transition"]):
        steps.setdefault(m.episode, []).append((m.observation, m.action))
    return {k: (np.array([o for o, _ in v]), np.array([a for _, a in v])) for k, v in steps.items()}


def linear_fit(eps, columns):
    """Weights (observation columns, then a bias) of the first action on the observation, and R^2."""
    obs = np.concatenate([o[:FIRST_STEPS, columns] for o, _ in eps.values()])
    act = np.concatenate([a[:FIRST_STEPS, 0] for _, a in eps.values()])
    x = np.c_[obs, np.ones(len(obs))]
    w = np.linalg.lstsq(x, act, rcond=None)[0]
    return w, 1 - ((x @ w - act) ** 2).mean() / act.var()


def main(expert_bag, ck_path, run_bag):
    np.set_printoptions(precision=3, suppress=True, linewidth=160)
    expert, run = episodes(expert_bag), episodes(run_bag)
    if sorted(expert) != sorted(run) or any(not np.allclose(expert[k][0][0], run[k][0][0]) for k in run):
        sys.exit("the two bags do not start from the same resets: record both with the same --seed")
    columns = np.nonzero(np.concatenate([o for o, _ in expert.values()]).std(0) > 0)[0]
    first_action = np.array([abs(expert[k][1][0, 0]) for k in sorted(expert)])
    rank = {int(k): r + 1 for r, k in enumerate(np.argsort(-first_action))}
    failed = [k for k in sorted(run) if len(run[k][0]) < len(expert[k][0])]
    print(f"{len(failed)} of {len(run)} episodes end early: {failed}, "
          f"ranks by the expert's first |action|: {[rank[k] for k in failed]}")
    w_expert, r2 = linear_fit(expert, columns)
    print(f"observation columns {columns.tolist()}; linear fit of the first {FIRST_STEPS} steps' actions:")
    print(f"  expert {w_expert}  R^2 {r2:.3f}")
    w, r2 = linear_fit(run, columns)
    print(f"  run    {w}  R^2 {r2:.3f}")
    ck = read_checkpoint(ck_path)
    logit, norm, _, indicator = load_discriminator(ck)
    critic = load_critic(ck)
    low, high = (ck["policy.squash_low"][0], ck["policy.squash_high"][0]) if "policy.squash_low" in ck else (-1, 1)
    judge = lambda obs, a: logit(np.vstack([norm(obs.T), np.zeros((int(indicator), len(obs))), a[None, :]]))  # noqa: E731
    for k in failed:
        obs, act = run[k]
        expert_act = np.c_[obs[:, columns], np.ones(len(obs))] @ w_expert
        judged = [judge(obs, a) for a in (act[:, 0], expert_act)]
        print(f"episode {k} ({len(obs)} steps), the discriminator's logit step by step")
        print(f"  of the policy's action                {judged[0]}")
        print(f"  of the expert's fit at the same state {judged[1]}")
        if critic:
            valued = [critic(obs.T, a[None, :]) for a in (act[:, 0], np.clip(expert_act, low, high))]
            print(f"  SAC's min Q of the policy's action    {valued[0]}")
            print(f"  of the expert's fit (clipped)         {valued[1]}")

    grid = np.linspace(low, high, GRID)
    print(f"the discriminator's best action a* (grid of {GRID}) at each episode's step t:")
    for t in PROBE_STEPS:
        states = [run[k][0][t] for k in sorted(run) if t < len(run[k][0])]
        tiled = [np.repeat(o[None, :], GRID, 0) for o in states]  # each state once a grid action
        logits = [judge(x, grid) for x in tiled]
        best = np.array([grid[z.argmax()] for z in logits])
        spread = np.median([np.ptp(z) for z in logits])
        expert_act = np.c_[np.array(states)[:, columns], np.ones(len(states))] @ w_expert
        policy_act = np.array([run[k][1][t, 0] for k in sorted(run) if t < len(run[k][0])])
        corr = np.corrcoef(best, expert_act)[0, 1] if best.std() > 0 and expert_act.std() > 0 else float("nan")
        print(f"  t {t:3d} ({len(states)} states): median |a*| {np.median(abs(best)):.3f}, |expert's| "
              f"{np.median(abs(expert_act)):.3f}, |policy's| {np.median(abs(policy_act)):.3f}; "
              f"corr(a*, expert's) {corr:.2f}; logit's range over the grid {spread:.2f}")
        if critic:  # how much the critics care which action is taken there
            q_range = np.median([np.ptp(critic(x.T, grid[None, :])) for x in tiled])
            print(f"          SAC's min Q: its range over the grid {q_range:.2f}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:4])
