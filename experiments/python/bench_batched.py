#!/usr/bin/python3
"""Throughput of uavmarl.VecEnv, the batched Python API, in agent-steps per second, beside
`uavmarl bench env` on one thread, measured in the same run.

Both step E environments (--envs, default 64, bench env's default) of N UAVs (--fleet,
default 8) on the built-in Brussels scenario with uniform random actions drawn beforehand,
observations included, for --steps steps per measurement after a quarter of that as
warm-up. Rounds alternate the two (`uavmarl bench env --threads 1`, then the Python loop
on one thread), so a neighbour's load falls on both alike; each prints its median of
--repeats measurements, and the summary gives the medians over rounds, their ratio and the
median of the rounds' own ratios; the target counts as met when both reach it.

    PYTHONPATH=build/python /usr/bin/python3 experiments/python/bench_batched.py
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

import uavmarl


def parse_args(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--uavmarl", default=os.path.join(here, "..", "..", "build", "uavmarl"),
                   help="the uavmarl executable (default: build/uavmarl)")
    p.add_argument("--fleet", type=int, default=8, help="UAVs per environment, N")
    p.add_argument("--envs", type=int, default=64, help="environments stepped together, E")
    p.add_argument("--steps", type=int, default=4000, help="steps per measurement")
    p.add_argument("--repeats", type=int, default=5, help="measurements per round")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--target", type=float, default=0.70,
                   help="the ratio to report as met or not (issue 11: 0.70)")
    args = p.parse_args(argv)
    for name in ("fleet", "envs", "steps", "repeats", "rounds"):
        if getattr(args, name) < 1:
            p.error(f"--{name} must be at least 1")
    return args


def bench_env_median(args, out_dir):
    """`uavmarl bench env`'s single-thread median at N = args.fleet, from its /bench table."""
    out = os.path.join(out_dir, "bench-env.h5")
    command = [args.uavmarl, "bench", "env", "--threads", "1", "--bench.envs", str(args.envs),
               "--bench.env_steps", str(args.steps), "--bench.repeats", str(args.repeats),
               "--out", out, "--overwrite"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"bench_batched: {' '.join(command)} exited {done.returncode}:\n"
                         f"{done.stdout}{done.stderr}")
    with h5py.File(out, "r") as f:
        rows = f["bench"][:]
    # The throughput row; the phase rows of the same N and threads follow it.
    match = rows[(rows["name"] == b"env_step_with_obs") & (rows["fleet_size"] == args.fleet) &
                 (rows["threads"] == 1)]
    if len(match) != 1:
        raise SystemExit(f"bench_batched: bench env measured no N = {args.fleet} on one thread "
                         f"(it measures N = {sorted(set(rows['fleet_size'].tolist()))})")
    return float(match["median"][0])


def python_median(args, envs, action_table):
    """The median agent-steps/s of VecEnv.step over args.repeats measurements."""
    steps_in_table = action_table.shape[0]
    step = envs.step

    def run(steps, cursor):
        start = time.perf_counter()
        for s in range(steps):
            step(action_table[(cursor + s) % steps_in_table])
        return steps * envs.num_envs * envs.num_agents / (time.perf_counter() - start)

    run(max(1, args.steps // 4), 0)  # warm-up
    return statistics.median(run(args.steps, r * args.steps) for r in range(args.repeats))


def main(argv):
    args = parse_args(argv)
    config = uavmarl.make_config(overrides={"fleet.size": args.fleet})
    envs = uavmarl.VecEnv(args.envs, config, seed=1, threads=1)
    rng = np.random.default_rng(12345)
    # Drawn beforehand, as bench env does: the figure is the simulator's, not numpy's.
    action_table = rng.integers(0, 5, size=(1024, args.envs, args.fleet), dtype=np.int8)
    cpu = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo")
                if line.startswith("model name")), "unknown CPU")
    print(f"bench_batched: N = {args.fleet} UAVs, E = {args.envs} environments, one thread, "
          f"{args.steps} steps x {args.repeats} repeats x {args.rounds} rounds; {cpu}")
    native, python = [], []
    with tempfile.TemporaryDirectory() as out_dir:
        for r in range(args.rounds):
            native.append(bench_env_median(args, out_dir))
            python.append(python_median(args, envs, action_table))
            print(f"  round {r + 1}: bench env {native[-1]:,.0f}  VecEnv {python[-1]:,.0f} "
                  f"agent-steps/s  ratio {python[-1] / native[-1]:.3f}", flush=True)
    native_median, python_median_value = statistics.median(native), statistics.median(python)
    ratio = python_median_value / native_median
    # A neighbour's burst can fall on one side of a round; the ratio within rounds is the
    # steadier figure on a shared machine.
    round_ratio = statistics.median(p / n for p, n in zip(python, native))
    print(f"bench env (C++, 1 thread):   {native_median:,.0f} agent-steps/s (median of rounds)")
    print(f"uavmarl.VecEnv (Python):     {python_median_value:,.0f} agent-steps/s (median of rounds)")
    print(f"ratio of the medians: {ratio:.3f}; median of the rounds' ratios: {round_ratio:.3f} "
          f"(target {args.target:.2f}: {'met' if min(ratio, round_ratio) >= args.target else 'not met'})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
