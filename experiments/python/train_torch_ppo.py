#!/usr/bin/python3
"""A small PPO in PyTorch on uavmarl's batched API (uavmarl.VecEnv), against random play.

One policy shared by every UAV (parameter sharing, as uavmarl's own algorithms), separate
actor and critic MLPs with tanh, GAE, the clipped surrogate, time-outs bootstrapped from
VecEnv.final_observations. Trains for --budget-s seconds of wall time (default 60) or
--agent-steps UAV actions, whichever ends first; then evaluates the trained policy (most
likely actions) and the registered `random` policy on the same episodes (`uavmarl eval
--seed EVAL_SEED`'s first --eval-episodes) and prints mean return and deliveries of both.

    PYTHONPATH=build/python /usr/bin/python3 experiments/python/train_torch_ppo.py \
        --config tests/algorithms/data/tiny.ini \
        --set scenario.file=tests/algorithms/data/tiny_scenario.csv --budget-s 60

With --agent-steps alone (no --budget-s) a run is a pure function of its arguments:
torch runs on one thread (--torch-threads) and every seed is fixed.
"""

import argparse
import json
import sys
import time

import numpy as np
import torch
from torch import nn

import uavmarl


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", action="append", default=[], metavar="INI",
                   help="an INI file of uavmarl keys (repeatable, later files win)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a uavmarl key, e.g. fleet.size=4 (repeatable)")
    p.add_argument("--budget-s", type=float, default=None,
                   help="training wall time in seconds (default 60 unless --agent-steps)")
    p.add_argument("--agent-steps", type=int, default=None,
                   help="training budget in UAV actions (deterministic)")
    p.add_argument("--num-envs", type=int, default=16, help="environments stepped together")
    p.add_argument("--rollout-steps", type=int, default=64, help="steps per env per iteration")
    p.add_argument("--epochs", type=int, default=8)
    p.add_argument("--minibatch", type=int, default=512, help="samples (UAV steps) per minibatch")
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--gae-lambda", type=float, default=0.95)
    p.add_argument("--clip", type=float, default=0.2)
    p.add_argument("--entropy", type=float, default=0.01, help="entropy coefficient")
    p.add_argument("--hidden", type=int, default=64, help="units in each of two hidden layers")
    p.add_argument("--seed", type=int, default=0, help="training environments and torch")
    p.add_argument("--eval-seed", type=int, default=1000, help="the evaluation episodes' seed")
    p.add_argument("--eval-episodes", type=int, default=100)
    p.add_argument("--torch-threads", type=int, default=1)
    p.add_argument("--json", action="store_true", help="print the result as one JSON line too")
    args = p.parse_args(argv)
    if args.budget_s is None and args.agent_steps is None:
        args.budget_s = 60.0
    for name in ("num_envs", "rollout_steps", "epochs", "minibatch", "hidden", "eval_episodes"):
        if getattr(args, name) < 1:
            p.error(f"--{name.replace('_', '-')} must be at least 1")
    return args


def make_config(args):
    overrides = {}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep:
            usage_error(f"--set {item!r}: expected KEY=VALUE")
        overrides[key.strip()] = value.strip()
    try:
        return uavmarl.make_config(ini=args.config, overrides=overrides)
    except ValueError as error:
        usage_error(str(error))


def usage_error(message):
    """Bad input: the message and exit code 2, as the uavmarl executable does."""
    print(f"train_torch_ppo: error: {message}", file=sys.stderr)
    sys.exit(2)


class ActorCritic(nn.Module):
    def __init__(self, observation_size, hidden, actions=5):
        super().__init__()

        def mlp(out, gain):
            layers = [nn.Linear(observation_size, hidden), nn.Tanh(),
                      nn.Linear(hidden, hidden), nn.Tanh(), nn.Linear(hidden, out)]
            for layer in layers:
                if isinstance(layer, nn.Linear):
                    nn.init.orthogonal_(layer.weight, np.sqrt(2))
                    nn.init.zeros_(layer.bias)
            nn.init.orthogonal_(layers[-1].weight, gain)
            return nn.Sequential(*layers)

        self.actor = mlp(actions, 0.01)
        self.critic = mlp(1, 1.0)

    def logits(self, x):
        return self.actor(x)

    def value(self, x):
        return self.critic(x).squeeze(-1)


class Rollout:
    """Buffers for T steps of E environments x N UAVs, allocated once."""

    def __init__(self, steps, envs, agents, observation_size):
        shape = (steps, envs, agents)
        self.obs = np.zeros(shape + (observation_size,), np.float32)
        self.actions = np.zeros(shape, np.int64)
        self.logp = np.zeros(shape, np.float32)
        self.values = np.zeros(shape, np.float32)
        self.rewards = np.zeros(shape, np.float32)
        self.done = np.zeros((steps, envs), np.float32)


def collect(envs, net, buf, stats, gamma):
    """Fills BUF with one rollout, bootstrapping time-outs into the reward."""
    obs, rewards = envs.observations, envs.rewards
    terminated, truncated = envs.terminated, envs.truncated
    with torch.no_grad():
        for t in range(buf.obs.shape[0]):
            np.copyto(buf.obs[t], obs)
            x = torch.from_numpy(buf.obs[t])
            dist = torch.distributions.Categorical(logits=net.logits(x))
            action = dist.sample()
            buf.actions[t] = action.numpy()
            buf.logp[t] = dist.log_prob(action).numpy()
            buf.values[t] = net.value(x).numpy()
            envs.step(buf.actions[t])
            buf.rewards[t] = rewards
            buf.done[t] = terminated | truncated
            if truncated.any():  # a time-out is not an end: bootstrap from the last state
                k = np.flatnonzero(truncated)
                last = torch.from_numpy(envs.final_observations[k].copy())
                buf.rewards[t, k] += gamma * net.value(last).numpy()
            for k in envs.done_envs():
                stats.append(envs.episode_metrics(k))
        next_value = net.value(torch.from_numpy(obs.copy())).numpy()
    return next_value


def advantages(buf, next_value, gamma, lam):
    steps = buf.rewards.shape[0]
    adv = np.zeros_like(buf.rewards)
    running = np.zeros_like(next_value)
    for t in reversed(range(steps)):
        following = next_value if t == steps - 1 else buf.values[t + 1]
        alive = (1.0 - buf.done[t])[:, None]
        delta = buf.rewards[t] + gamma * following * alive - buf.values[t]
        running = delta + gamma * lam * alive * running
        adv[t] = running
    return adv, adv + buf.values


def update(net, optimiser, buf, adv, returns, args, generator):
    d = buf.obs.shape[-1]
    obs = torch.from_numpy(buf.obs.reshape(-1, d))
    actions = torch.from_numpy(buf.actions.reshape(-1))
    old_logp = torch.from_numpy(buf.logp.reshape(-1))
    adv_t = torch.from_numpy(adv.reshape(-1))
    adv_t = (adv_t - adv_t.mean()) / (adv_t.std() + 1e-8)
    returns_t = torch.from_numpy(returns.reshape(-1))
    samples = obs.shape[0]
    for _ in range(args.epochs):
        order = torch.randperm(samples, generator=generator)
        for start in range(0, samples, args.minibatch):
            i = order[start:start + args.minibatch]
            dist = torch.distributions.Categorical(logits=net.logits(obs[i]))
            ratio = torch.exp(dist.log_prob(actions[i]) - old_logp[i])
            surrogate = torch.min(ratio * adv_t[i],
                                  torch.clamp(ratio, 1 - args.clip, 1 + args.clip) * adv_t[i])
            value_loss = (net.value(obs[i]) - returns_t[i]).pow(2).mean()
            loss = -surrogate.mean() + 0.5 * value_loss - args.entropy * dist.entropy().mean()
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()


def evaluate(config, act, episodes, seed):
    """Mean return, deliveries and success of `uavmarl eval --seed SEED`'s first EPISODES
    episodes, actions from act(envs)."""
    envs = uavmarl.VecEnv(min(episodes, 32), config, seed=seed)
    found = {}
    while len(found) < episodes:
        envs.step(act(envs))
        for k in envs.done_envs():
            metrics = envs.episode_metrics(k)
            if metrics["episode"] < episodes:
                found[metrics["episode"]] = metrics
    rows = [found[e] for e in range(episodes)]
    return {"return": float(np.mean([m["episode_return"] for m in rows])),
            "delivered": float(np.mean([m["delivered"] for m in rows])),
            "success": float(np.mean([m["success"] for m in rows]))}


def train(args, config):
    torch.manual_seed(args.seed)
    generator = torch.Generator().manual_seed(args.seed)
    envs = uavmarl.VecEnv(args.num_envs, config, seed=args.seed)
    net = ActorCritic(envs.observation_size, args.hidden)
    optimiser = torch.optim.Adam(net.parameters(), lr=args.lr, eps=1e-5)
    buf = Rollout(args.rollout_steps, envs.num_envs, envs.num_agents, envs.observation_size)
    per_iteration = args.rollout_steps * envs.num_envs * envs.num_agents
    start, agent_steps, iterations, stats = time.monotonic(), 0, 0, []
    while True:
        if args.agent_steps is not None and agent_steps + per_iteration > args.agent_steps:
            break
        if args.budget_s is not None and time.monotonic() - start >= args.budget_s:
            break
        next_value = collect(envs, net, buf, stats, args.gamma)
        adv, returns = advantages(buf, next_value, args.gamma, args.gae_lambda)
        update(net, optimiser, buf, adv, returns, args, generator)
        agent_steps += per_iteration
        iterations += 1
        if iterations % 10 == 0 and stats:
            recent = stats[-100:]
            print(f"iteration {iterations}: {agent_steps} agent steps, "
                  f"{time.monotonic() - start:.1f} s, return "
                  f"{np.mean([m['episode_return'] for m in recent]):.1f}, delivered "
                  f"{np.mean([m['delivered'] for m in recent]):.2f}", flush=True)
    return net, agent_steps, iterations, time.monotonic() - start


def main(argv):
    args = parse_args(argv)
    torch.set_num_threads(args.torch_threads)
    # Argument checks cost more than the small networks here; the inputs are ours.
    torch.distributions.Distribution.set_default_validate_args(False)
    config = make_config(args)
    net, agent_steps, iterations, seconds = train(args, config)

    def trained(envs):
        with torch.no_grad():
            logits = net.logits(torch.from_numpy(envs.observations.copy()))
        return logits.argmax(-1).numpy()

    random_policy = uavmarl.Policy.heuristic("random")
    result = {
        "agent_steps": agent_steps, "iterations": iterations, "train_s": seconds,
        "random": evaluate(config, random_policy.act_env, args.eval_episodes, args.eval_seed),
        "trained": evaluate(config, trained, args.eval_episodes, args.eval_seed),
    }
    print(f"trained {iterations} iterations, {agent_steps} agent steps in {seconds:.1f} s")
    print(f"{args.eval_episodes} evaluation episodes (seed {args.eval_seed}):")
    print(f"  {'policy':8} {'return':>10} {'delivered':>10} {'success':>8}")
    for name in ("random", "trained"):
        r = result[name]
        print(f"  {name:8} {r['return']:10.1f} {r['delivered']:10.2f} {r['success']:8.2f}")
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
