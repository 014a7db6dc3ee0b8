#!/usr/bin/env python3
"""The absorbing state's reward against the demonstrations', from a run's final checkpoint (its
discriminator and the observation statistics it sees): the figures of the verdict's
inverted_pendulum and inverted_double_pendulum paragraphs.
  python3 absorbing_reward.py <run dir>/checkpoint.ck data/demos/<task>.bag
For a tanh discriminator with `absorbing: true`: gail_gp's (`disc_obs_normalizer: shared`,
gail's reward -log(1 - D)) or dac's (`disc_obs_normalizer: none`, the logit as reward), whose
checkpoint also holds the replay buffer: the policy's last REPLAY_PAIRS pairs are judged too,
and under SAC the entropy term each side of a fall pays (alpha times the policy's entropy on a live
step: the median of progress.csv's sac_entropy over the run's last 50 iterations, beside the
checkpoint, else the target it is tuned to; on the absorbing state the target entropy with
sac/absorbing_entropy target, else nothing)."""
import csv
import os
import struct
import sys

import numpy as np
import rosbag

REPLAY_PAIRS = 20000


def read_checkpoint(path):
    """name -> bytes, or doubles (the layout of src/core/checkpoint.cpp)."""
    data = open(path, "rb").read()
    count, at, out = struct.unpack_from("<I", data, 12)[0], 16, {}
    for _ in range(count):
        (n,) = struct.unpack_from("<I", data, at)
        name, is_bytes = data[at + 4:at + 4 + n].decode(), data[at + 4 + n]
        (length,) = struct.unpack_from("<Q", data, at + 5 + n)
        start = at + 13 + n
        out[name] = data[start:start + length] if is_bytes else np.frombuffer(data[start:start + 8 * length], "<f8")
        at = start + length * (1 if is_bytes else 8)
    return out


def dims(ck):
    """(obs_dim, act_dim) of a checkpoint."""
    return tuple(struct.unpack("<q", ck[k])[0] for k in ("obs_dim", "act_dim"))


def learning_params(ck):
    """key -> value (as text) of the session's learning-parameter record, one `key: value` a line;
    a key left unset is absent."""
    return dict(line.split(": ", 1) for line in ck["session.learning_params"].decode().splitlines())


def layer_sizes(text):
    """A recorded list of layer sizes, e.g. {100,100}."""
    return [int(h) for h in text.strip("{}").split(",")]


def mlp(p, sizes, activation):
    """The network of src/core/mlp.cpp's parameter vector p: columns in, rows out."""
    layers, at = [], 0
    for fan_in, fan_out in zip(sizes, sizes[1:]):  # each layer: weights (out x in, column-major), biases
        layers.append((p[at:at + fan_in * fan_out].reshape(fan_in, fan_out).T, p[at + fan_in * fan_out:][:fan_out]))
        at += fan_in * fan_out + fan_out
    if at != len(p):
        sys.exit(f"a network of sizes {sizes} has {at} parameters, the checkpoint {len(p)}")

    def forward(x):
        for i, (w, b) in enumerate(layers):
            x = w @ x + b[:, None]
            x = activation(x) if i < len(layers) - 1 else x
        return x
    return forward


def load_critic(ck):
    """SAC's min_j Q_j(observation, action) of a dac checkpoint (its learner sac), on raw
    observations (the off-policy loop does not normalize them) at live states, or None."""
    if "sac.critic1" not in ck:
        return None
    obs_dim, act_dim = dims(ck)
    params = learning_params(ck)
    activation = np.tanh if params["sac/activation"] == "tanh" else (lambda x: np.maximum(x, 0))
    sizes = [obs_dim + 1 + act_dim, *layer_sizes(params["sac/hidden"]), 1]
    nets = [mlp(ck[f"sac.critic{j}"], sizes, activation) for j in (1, 2)]
    return lambda obs, a: np.minimum(*(q(np.vstack([obs, np.zeros((1, obs.shape[1])), a])) for q in nets))[0]  # noqa: E731


def load_discriminator(ck):
    """(logit, norm, params, indicator) of a checkpoint's discriminator: logit of stacked
    [observation; indicator; action] columns (without the indicator's row where indicator is
    False: a run without absorbing states), the observation transform it sees, and the session's
    learning_params."""
    obs_dim, act_dim = dims(ck)
    params = learning_params(ck)
    hidden = layer_sizes(params["discriminator/hidden"])
    count = lambda sizes: sum((a + 1) * b for a, b in zip(sizes, sizes[1:]))  # noqa: E731
    indicator = count([obs_dim + 1 + act_dim, *hidden, 1]) == len(ck["disc"])
    net = mlp(ck["disc"], [obs_dim + indicator + act_dim, *hidden, 1], np.tanh)
    logit = lambda x: net(x)[0]  # noqa: E731

    if params.get("disc_obs_normalizer") == "none":  # dac's default: the raw observations
        norm = lambda o: o  # noqa: E731
    else:
        mean, var = ck["obs_norm.mean"], ck["obs_norm.m2"] / ck["obs_norm.count"][0]
        clip = ck["obs_norm.clip"][0]
        norm = lambda o: np.clip((o - mean[:, None]) / np.sqrt(var[:, None] + 1e-8), -clip, clip)  # noqa: E731
    return logit, norm, params, indicator


def final_entropy(ck_path, default):
    """The median of sac_entropy over the last 50 rows of the run's progress.csv, else default."""
    path = os.path.join(os.path.dirname(ck_path), "progress.csv")
    if not os.path.exists(path):
        return default
    with open(path, newline="") as f:
        values = [float(r["sac_entropy"]) for r in csv.DictReader(f) if r.get("sac_entropy")]
    return float(np.median(values[-50:])) if values else default


def main(ck_path, bag_path):
    ck = read_checkpoint(ck_path)
    obs_dim, act_dim = dims(ck)
    logit, norm, params, indicator = load_discriminator(ck)
    if not indicator:
        sys.exit(f"{ck_path}: its discriminator has no absorbing indicator (a run without absorbing states)")
    obs, act = [], []
    for _, m, _ in rosbag.Bag(bag_path).read_messages(topics=["/expert/transition"]):
        obs.append(m.observation)
        act.append(m.action)
    obs, act = np.array(obs).T, np.array(act).T
    expert = logit(np.vstack([norm(obs), np.zeros((1, obs.shape[1])), act]))
    absorbing = logit(np.vstack([norm(np.zeros((obs_dim, 1))), np.ones((1, 1)), np.zeros((act_dim, 1))]))[0]
    # dac's reward is the logit; gail's -log(1 - D).
    reward = (lambda z: z) if ck.get("algorithm") == b"dac" else (lambda z: np.logaddexp(0.0, z))  # noqa: E731
    gamma = float(params["gamma"])
    print(f"expert pairs: logit median {np.median(expert):.2f}, reward median {np.median(reward(expert)):.2f}")
    if "replay.size" in ck:  # stored as [observation; indicator] columns, the indicator already in
        n, newest = (struct.unpack("<q", ck[k])[0] for k in ("replay.size", "replay.next"))
        pairs = np.vstack([ck["replay.obs"].reshape(n, obs_dim + 1).T, ck["replay.actions"].reshape(n, act_dim).T])
        pairs = np.roll(pairs, -newest % n, axis=1)  # oldest first, once the ring has wrapped
        policy = reward(logit(pairs[:, -REPLAY_PAIRS:]))
        print(f"policy's last {min(n, REPLAY_PAIRS)} replay pairs: reward median {np.median(policy):.2f}, "
              f"mean {policy.mean():.2f}")
    print(f"absorbing state: logit {absorbing:.2f}, reward {reward(absorbing):.2f} a step, "
          f"{reward(absorbing) / (1 - gamma):.1f} in all (gamma {gamma})")
    if "sac.log_alpha" in ck and "replay.size" in ck:  # SAC's soft reward: a live step adds alpha * entropy
        alpha = np.exp(ck["sac.log_alpha"][0])
        target = float(params.get("sac/target_entropy", -act_dim))
        entropy = final_entropy(ck_path, target)  # below the target where sac/max_alpha holds alpha
        term = alpha * entropy
        absorbing_term = alpha * target if params.get("sac/absorbing_entropy") == "target" else 0.0
        live, dead = policy.mean() + term, reward(absorbing) + absorbing_term
        print(f"SAC (alpha {alpha:.3f}, entropy {entropy:.2f}, target {target:g}): a live step earns "
              f"{policy.mean():.2f} {term:+.2f} = {live:.2f}, the absorbing state {reward(absorbing):.2f} {absorbing_term:+.2f} = "
              f"{dead:.2f}; living forever beats falling by {(live - dead) / (1 - gamma):.1f}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
