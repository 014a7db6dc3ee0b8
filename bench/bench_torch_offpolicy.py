#!/usr/bin/python3
"""The updates of bench/bench_offpolicy.cpp in PyTorch float32, written the way CleanRL writes them.

Separate nn.Sequential networks (Linear/ReLU), rows are samples, one thread. Obs 17, act 6, batch 256.
  SacUpdate/h{64,256}/b256  twin soft Q update against the min of the target twins, the actor's
                            reparameterized loss (alpha log pi - min Q), the log-alpha loss, Polyak
                            targets: four optimizers' steps, as CleanRL's sac_continuous_action
  Td3Update/h{64,256}/b256  the twin Q update against the smoothed target action, the actor's
                            -Q1 and Polyak targets every second update: a cycle of two, halved
  Sgemm/n256                torch.mm of two 256 x 256 float32 matrices (the BLAS torch calls)
Timing: time.perf_counter (--clock cpu: time.thread_time), median over --runs runs of the mean per
call. Prints one JSON object: {"torch": ..., "threads": 1, "results": {case: microseconds}}.
"""
import argparse
import json
import statistics
import time

import torch
import torch.nn as nn
import torch.nn.functional as F

OBS, ACT, BATCH = 17, 6, 256
LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0
CLOCK = time.perf_counter


def mlp(sizes):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


def measure(fn, runs, target=0.3, warmup=3):
    for _ in range(warmup):
        fn()
    t0 = CLOCK()
    fn()
    once = max(CLOCK() - t0, 1e-7)
    n = max(1, int(target / once))
    times = []
    for _ in range(runs):
        t0 = CLOCK()
        for _ in range(n):
            fn()
        times.append((CLOCK() - t0) / n)
    return statistics.median(times) * 1e6


def batch():
    return (torch.randn(BATCH, OBS), torch.tanh(0.5 * torch.randn(BATCH, ACT)), torch.randn(BATCH),
            torch.randn(BATCH, OBS), torch.zeros(BATCH))


class Actor(nn.Module):
    def __init__(self, h):
        super().__init__()
        self.trunk = nn.Sequential(nn.Linear(OBS, h), nn.ReLU(), nn.Linear(h, h), nn.ReLU())
        self.mean = nn.Linear(h, ACT)
        self.log_std = nn.Linear(h, ACT)

    def sample(self, obs):
        x = self.trunk(obs)
        mean, log_std = self.mean(x), torch.tanh(self.log_std(x))
        log_std = LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (log_std + 1)
        normal = torch.distributions.Normal(mean, log_std.exp())
        u = normal.rsample()
        a = torch.tanh(u)
        log_prob = normal.log_prob(u) - torch.log(1 - a.pow(2) + 1e-6)
        return a, log_prob.sum(1)


def sac_update(h):
    actor = Actor(h)
    qf1, qf2 = mlp([OBS + ACT, h, h, 1]), mlp([OBS + ACT, h, h, 1])
    qf1_t, qf2_t = mlp([OBS + ACT, h, h, 1]), mlp([OBS + ACT, h, h, 1])
    qf1_t.load_state_dict(qf1.state_dict())
    qf2_t.load_state_dict(qf2.state_dict())
    q_opt = torch.optim.Adam(list(qf1.parameters()) + list(qf2.parameters()), lr=1e-3)
    a_opt = torch.optim.Adam(actor.parameters(), lr=3e-4)
    log_alpha = torch.zeros(1, requires_grad=True)
    alpha_opt = torch.optim.Adam([log_alpha], lr=1e-3)
    obs, act, rew, nxt, done = batch()
    gamma, tau, target_entropy = 0.99, 0.005, -ACT

    def step():
        alpha = log_alpha.exp().item()
        with torch.no_grad():
            na, nlp = actor.sample(nxt)
            x = torch.cat([nxt, na], 1)
            q_next = torch.min(qf1_t(x), qf2_t(x)).view(-1) - alpha * nlp
            y = rew + (1 - done) * gamma * q_next
        x = torch.cat([obs, act], 1)
        q_loss = F.mse_loss(qf1(x).view(-1), y) + F.mse_loss(qf2(x).view(-1), y)
        q_opt.zero_grad()
        q_loss.backward()
        q_opt.step()
        pa, lp = actor.sample(obs)
        x = torch.cat([obs, pa], 1)
        actor_loss = (alpha * lp - torch.min(qf1(x), qf2(x)).view(-1)).mean()
        a_opt.zero_grad()
        actor_loss.backward()
        a_opt.step()
        alpha_loss = (-log_alpha.exp() * (lp.detach() + target_entropy)).mean()
        alpha_opt.zero_grad()
        alpha_loss.backward()
        alpha_opt.step()
        with torch.no_grad():
            for net, tgt in ((qf1, qf1_t), (qf2, qf2_t)):
                for p, tp in zip(net.parameters(), tgt.parameters()):
                    tp.data.copy_(tau * p.data + (1 - tau) * tp.data)
    return step


def td3_update(h):
    actor, actor_t = mlp([OBS, h, h, ACT]), mlp([OBS, h, h, ACT])
    actor_t.load_state_dict(actor.state_dict())
    qf1, qf2 = mlp([OBS + ACT, h, h, 1]), mlp([OBS + ACT, h, h, 1])
    qf1_t, qf2_t = mlp([OBS + ACT, h, h, 1]), mlp([OBS + ACT, h, h, 1])
    qf1_t.load_state_dict(qf1.state_dict())
    qf2_t.load_state_dict(qf2.state_dict())
    q_opt = torch.optim.Adam(list(qf1.parameters()) + list(qf2.parameters()), lr=3e-4)
    a_opt = torch.optim.Adam(actor.parameters(), lr=3e-4)
    obs, act, rew, nxt, done = batch()
    gamma, tau = 0.99, 0.005

    def update(actor_too):
        with torch.no_grad():
            noise = (torch.randn_like(act) * 0.2).clamp(-0.5, 0.5)
            na = (torch.tanh(actor_t(nxt)) + noise).clamp(-1, 1)
            x = torch.cat([nxt, na], 1)
            y = rew + (1 - done) * gamma * torch.min(qf1_t(x), qf2_t(x)).view(-1)
        x = torch.cat([obs, act], 1)
        q_loss = F.mse_loss(qf1(x).view(-1), y) + F.mse_loss(qf2(x).view(-1), y)
        q_opt.zero_grad()
        q_loss.backward()
        q_opt.step()
        if actor_too:
            actor_loss = -qf1(torch.cat([obs, torch.tanh(actor(obs))], 1)).mean()
            a_opt.zero_grad()
            actor_loss.backward()
            a_opt.step()
            with torch.no_grad():
                for net, tgt in ((actor, actor_t), (qf1, qf1_t), (qf2, qf2_t)):
                    for p, tp in zip(net.parameters(), tgt.parameters()):
                        tp.data.copy_(tau * p.data + (1 - tau) * tp.data)

    def cycle():  # two updates, the second with the actor's
        update(False)
        update(True)
    return cycle


def main():
    global CLOCK
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--clock", choices=["wall", "cpu"], default="wall")
    args = ap.parse_args()
    if args.clock == "cpu":
        CLOCK = time.thread_time
    torch.set_num_threads(1)
    torch.manual_seed(1)
    results = {}
    for h in (64, 256):
        results[f"SacUpdate/h{h}/b256"] = measure(sac_update(h), args.runs)
        results[f"Td3Update/h{h}/b256"] = measure(td3_update(h), args.runs) / 2
    a, b = torch.randn(256, 256), torch.randn(256, 256)
    results["Sgemm/n256"] = measure(lambda: torch.mm(a, b), args.runs)
    print(json.dumps({"torch": torch.__version__, "threads": torch.get_num_threads(), "results": results}))


if __name__ == "__main__":
    main()
