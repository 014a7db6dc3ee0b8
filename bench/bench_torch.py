#!/usr/bin/python3
"""The shapes of bench/bench_core.cpp in PyTorch, written the way a Python RL stack writes them.

nn.Sequential of Linear/Tanh, rows are samples, one thread (like our single-threaded Eigen code).
Cases (same names as bench_core):
  MlpForward/h{64,100}/b{64,256,2048}          forward under torch.no_grad() (what a rollout does)
  MlpForwardBackward/h{64,100}/b{64,256,2048}  zero_grad + forward + out.sum().backward()
  PpoEpoch/h64/n2048                           one CleanRL-style PPO epoch, 32 minibatches of 64
  DiscEpoch/gail/h100/n2048                    4 steps of 512 expert + 512 policy, BCEWithLogitsLoss
  DiscEpoch/gail_gp/h100/n2048                 the same + 10 * gradient penalty (create_graph=True)

Timing: time.perf_counter (or time.thread_time with --clock cpu), median over --runs runs of the
mean per call; the PPO and discriminator cases restore parameters and optimizer state before each
call, outside the timed region.
Prints one JSON object: {"torch": ..., "threads": 1, "blas": ..., "results": {dtype: {case: microseconds}}}.

Run with Debian's interpreter (/usr/bin/python3), which has python3-torch.
"""
import argparse
import copy
import json
import math
import os
import statistics
import sys
import time

import torch
import torch.nn as nn
from torch.distributions.normal import Normal

OBS, ACT = 17, 6


def mlp(sizes):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(nn.Tanh())
    return nn.Sequential(*layers)


def orthogonal_init(net, hidden_gain, output_gain):
    linears = [m for m in net if isinstance(m, nn.Linear)]
    for i, lin in enumerate(linears):
        nn.init.orthogonal_(lin.weight, output_gain if i + 1 == len(linears) else hidden_gain)
        nn.init.zeros_(lin.bias)
    return net


CLOCK = time.perf_counter  # --clock cpu: time.thread_time (robust on a machine shared with other jobs)


def measure(fn, reset=None, runs=5, target=0.08, warmup=3):
    """Median over `runs` of the mean seconds per fn() call; reset() runs untimed before each call."""
    for _ in range(warmup):
        if reset:
            reset()
        fn()
    # Calibrate the calls per run so that one run takes about `target` seconds.
    t0 = CLOCK()
    if reset:
        reset()
    fn()
    once = max(CLOCK() - t0, 1e-7)
    n = max(1, int(target / once))
    per_call = []
    for _ in range(runs):
        if reset:
            total = 0.0
            for _ in range(n):
                reset()
                t0 = CLOCK()
                fn()
                total += CLOCK() - t0
        else:
            t0 = CLOCK()
            for _ in range(n):
                fn()
            total = CLOCK() - t0
        per_call.append(total / n)
    return statistics.median(per_call)


def snapshot(module, optimizer):
    params = [p.detach().clone() for p in module.parameters()]
    opt_state = copy.deepcopy(optimizer.state_dict())

    def restore():
        with torch.no_grad():
            for p, saved in zip(module.parameters(), params):
                p.copy_(saved)
        optimizer.load_state_dict(opt_state)

    return restore


# --- MLP ------------------------------------------------------------------------------------------

def mlp_cases(dtype, runs):
    out = {}
    for h in (64, 100):
        for b in (64, 256, 2048):
            torch.manual_seed(1)
            net = orthogonal_init(mlp([OBS, h, h, ACT]), math.sqrt(2), 1.0).to(dtype)
            x = torch.randn(b, OBS, dtype=dtype)

            def forward():
                with torch.no_grad():
                    return net(x)

            def forward_backward():
                net.zero_grad()
                net(x).sum().backward()

            out[f"MlpForward/h{h}/b{b}"] = measure(forward, runs=runs)
            out[f"MlpForwardBackward/h{h}/b{b}"] = measure(forward_backward, runs=runs)
    return out


# --- PPO ------------------------------------------------------------------------------------------

class Agent(nn.Module):
    def __init__(self):
        super().__init__()
        self.critic = orthogonal_init(mlp([OBS, 64, 64, 1]), math.sqrt(2), 1.0)
        self.actor_mean = orthogonal_init(mlp([OBS, 64, 64, ACT]), math.sqrt(2), 0.01)
        self.actor_logstd = nn.Parameter(torch.zeros(1, ACT))

    def get_action_and_value(self, x, action=None):
        mean = self.actor_mean(x)
        std = self.actor_logstd.expand_as(mean).exp()
        dist = Normal(mean, std)
        if action is None:
            action = dist.sample()
        return action, dist.log_prob(action).sum(1), dist.entropy().sum(1), self.critic(x)


def ppo_case(dtype, runs):
    n, minibatches, clip, vf_coef, ent_coef, max_grad_norm = 2048, 32, 0.2, 0.5, 0.0, 0.5
    mb = n // minibatches
    torch.manual_seed(3)
    agent = Agent().to(dtype)
    optimizer = torch.optim.Adam(agent.parameters(), lr=3e-4, eps=1e-5)
    obs = torch.randn(n, OBS, dtype=dtype)
    with torch.no_grad():
        actions, logprobs, _, _ = agent.get_action_and_value(obs)
        logprobs += 0.01 * torch.randn(n, dtype=dtype)
    values = torch.randn(n, dtype=dtype)
    advantages = torch.randn(n, dtype=dtype)
    returns = values + advantages

    def epoch():
        inds = torch.randperm(n)
        clipfracs = []
        for start in range(0, n, mb):
            idx = inds[start:start + mb]
            _, newlogprob, entropy, newvalue = agent.get_action_and_value(obs[idx], actions[idx])
            logratio = newlogprob - logprobs[idx]
            ratio = logratio.exp()
            with torch.no_grad():
                approx_kl = ((ratio - 1) - logratio).mean()
                clipfracs.append(((ratio - 1.0).abs() > clip).float().mean().item())
            mb_adv = advantages[idx]
            mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8)
            pg_loss = torch.max(-mb_adv * ratio, -mb_adv * torch.clamp(ratio, 1 - clip, 1 + clip)).mean()
            newvalue = newvalue.view(-1)
            v_unclipped = (newvalue - returns[idx]) ** 2
            v_clipped = values[idx] + torch.clamp(newvalue - values[idx], -clip, clip)
            v_loss = 0.5 * torch.max(v_unclipped, (v_clipped - returns[idx]) ** 2).mean()
            loss = pg_loss - ent_coef * entropy.mean() + vf_coef * v_loss
            optimizer.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(agent.parameters(), max_grad_norm)
            optimizer.step()
        return approx_kl, clipfracs

    epoch()  # creates the Adam state, as our warm-up does
    return {"PpoEpoch/h64/n2048": measure(epoch, reset=snapshot(agent, optimizer), runs=runs, target=0.3)}


# --- Discriminator --------------------------------------------------------------------------------

def disc_cases(dtype, runs):
    n, minibatches, inp = 2048, 4, OBS + ACT
    mb = n // minibatches
    out = {}
    for name, gp_coef in (("gail", 0.0), ("gail_gp", 10.0)):
        torch.manual_seed(4)
        disc = orthogonal_init(mlp([inp, 100, 100, 1]), math.sqrt(2), 1.0).to(dtype)
        optimizer = torch.optim.Adam(disc.parameters(), lr=3e-4, eps=1e-8)
        bce = nn.BCEWithLogitsLoss()
        expert = 0.5 + torch.randn(n, inp, dtype=dtype)
        policy = torch.randn(n, inp, dtype=dtype)
        ones = torch.ones(mb, 1, dtype=dtype)
        zeros = torch.zeros(mb, 1, dtype=dtype)

        def epoch():
            perm = torch.randperm(n)
            for m in range(minibatches):
                pol = policy[perm[m * mb:(m + 1) * mb]]
                exp = expert[torch.randint(0, n, (mb,))]
                logits = disc(torch.cat([exp, pol]))
                loss = bce(logits[:mb], ones) + bce(logits[mb:], zeros)
                if gp_coef > 0:
                    u = torch.rand(mb, 1, dtype=dtype)
                    mixed = (pol + u * (exp - pol)).requires_grad_(True)
                    g, = torch.autograd.grad(disc(mixed).sum(), mixed, create_graph=True)
                    loss = loss + gp_coef * ((g.norm(2, dim=1) - 1) ** 2).mean()
                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
                with torch.no_grad():
                    acc_e = (logits[:mb] > 0).float().mean()
                    acc_p = (logits[mb:] < 0).float().mean()
            return acc_e, acc_p

        epoch()
        out[f"DiscEpoch/{name}/h100/n2048"] = measure(epoch, reset=snapshot(disc, optimizer), runs=runs,
                                                      target=0.3)
    return out


def loaded_blas():
    """The BLAS library this process actually mapped (torch's GEMMs go through it)."""
    torch.mm(torch.ones(8, 8), torch.ones(8, 8))
    try:
        with open("/proc/self/maps") as maps:
            libs = {line.split()[-1] for line in maps if ".so" in line}
    except OSError:
        return "unknown"
    hits = sorted(lib for lib in libs if any(k in os.path.basename(lib) for k in ("blas", "mkl", "blis")))
    return ", ".join(os.path.realpath(h) for h in hits) or "none"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dtypes", default="float32,float64", help="comma-separated: float32,float64")
    parser.add_argument("--runs", type=int, default=5, help="timed runs per case (median reported)")
    parser.add_argument("--filter", default="", help="only cases whose name contains this")
    parser.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                        help="wall: time.perf_counter; cpu: time.thread_time (torch runs on this thread)")
    args = parser.parse_args()
    global CLOCK
    CLOCK = time.perf_counter if args.clock == "wall" else time.thread_time

    torch.set_num_threads(1)
    torch.set_num_interop_threads(1)
    results = {}
    for name in args.dtypes.split(","):
        dtype = {"float32": torch.float32, "float64": torch.float64}[name.strip()]
        secs = {}
        for prefix, group in (("Mlp", mlp_cases), ("PpoEpoch", ppo_case), ("DiscEpoch", disc_cases)):
            if args.filter and not (prefix in args.filter or args.filter in prefix):
                continue  # no case of this group can match
            secs.update(group(dtype, args.runs))
        results[name.strip()] = {k: v * 1e6 for k, v in secs.items() if args.filter in k}
    json.dump({"torch": torch.__version__, "threads": torch.get_num_threads(), "blas": loaded_blas(),
               "clock": args.clock, "results": results},
              sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
