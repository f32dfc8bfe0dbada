#!/usr/bin/python3
"""Compares two evaluations of the same episodes, episode by episode.

A.h5 and B.h5 are results of `uavmarl eval` or `uavmarl train` (its final evaluation), or
sweep cells, whose /eval/episodes were played from the same episode seeds (same
`eval.episodes` and `run.seed`). Each episode starts from the same seed in both, so its
early arrivals are shared, and the difference of a metric between A and B per episode
has much less spread than either metric: the paired 95% interval of the mean difference
decides "A beats B" where the two separate intervals overlap.

Prints, for each metric, A's mean, B's mean, the mean of the per-episode differences A - B
and its 95% interval (normal approximation, 1.96 standard errors), all over the episodes
where both values are defined (per-class on-time rates are NaN in an episode that created
no task of the class), so that A - B is the difference of the two means shown.

The two evaluations must be of one world: the environment's keys of their stored
configurations (sections grid, scenario, fleet, uav, tasks, clinic, comm, reward, mission)
must be equal where both files have them (a key newer than one file is not compared); the
policies may differ in anything else, their observation keys (obs.*) included.

Exit codes: 0 on success; 2 for a missing or unreadable file, a file without
/eval/episodes, files whose episode seeds or environments differ, or an unknown metric.
Needs Debian's python3-h5py and python3-numpy (scripts/setup.sh).
"""

import argparse
import math
import pathlib
import sys

import numpy as np
from result_file import UsageError, exit_code_of, open_result, read_config

DEFAULT_METRICS = ["success", "mission_time_s", "delivered", "deaths", "on_time_rate_critical",
                   "on_time_rate_urgent", "on_time_rate_standard", "episode_return"]
Z_95 = 1.96
# The sections of the stored configuration that describe the world (core/env/env_keys.cpp);
# obs.* only says what a learned policy sees, so two policies may differ there.
ENVIRONMENT_SECTIONS = ["grid", "scenario", "fleet", "uav", "tasks", "clinic", "comm", "reward",
                        "mission"]


def read_episodes(path):
    """(/eval/episodes of PATH as a structured numpy array, its environment's keys)."""
    with open_result(path) as file:
        if "eval/episodes" not in file:
            raise UsageError(f"{path}: no /eval/episodes (not a result of uavmarl eval or train?)")
        try:
            config = read_config(file)
        except KeyError as error:
            raise UsageError(f"{path}: {error}") from error
        environment = {f"{section}.{key}": value
                       for section in ENVIRONMENT_SECTIONS if config.has_section(section)
                       for key, value in config.items(section)}
        return file["eval/episodes"][()], environment


def environment_differences(a, b):
    """'key: A vs B' for every environment key both files have and whose values differ."""
    return [f"{key}: {a[key]} vs {b[key]}" for key in sorted(set(a) & set(b)) if a[key] != b[key]]


def paired_difference(a, b):
    """(mean of A - B, half-width of its 95% interval, episodes), A and B defined throughout."""
    d = a - b
    n = int(d.size)
    if n == 0:
        return math.nan, math.nan, 0
    half = Z_95 * float(np.std(d, ddof=1)) / math.sqrt(n) if n > 1 else math.nan
    return float(np.mean(d)), half, n


def comparison_rows(a, b, metrics):
    rows = []
    for metric in metrics:
        for name, episodes in (("A", a), ("B", b)):
            if metric not in episodes.dtype.names:
                raise UsageError(f"no metric '{metric}' in the episodes of {name}; allowed: "
                                 + ", ".join(episodes.dtype.names))
        x = np.asarray(a[metric], dtype=float)
        y = np.asarray(b[metric], dtype=float)
        defined = ~(np.isnan(x) | np.isnan(y))
        mean, half, n = paired_difference(x[defined], y[defined])
        mean_a = float(np.mean(x[defined])) if n else math.nan
        mean_b = float(np.mean(y[defined])) if n else math.nan
        rows.append((metric, mean_a, mean_b, mean, half, n))
    return rows


def format_rows(rows):
    lines = ["| metric | A | B | A - B, paired | 95% interval | episodes |",
             "|---|---|---|---|---|---|"]
    for metric, mean_a, mean_b, diff, half, n in rows:
        lines.append(f"| {metric} | {mean_a:.4f} | {mean_b:.4f} | {diff:+.4f} | "
                     f"[{diff - half:+.4f}, {diff + half:+.4f}] | {n} |")
    return "\n".join(lines)


def run(path_a, path_b, metrics):
    a, world_a = read_episodes(path_a)
    b, world_b = read_episodes(path_b)
    differences = environment_differences(world_a, world_b)
    if differences:
        raise UsageError(f"{path_a} and {path_b} were evaluated in different worlds ("
                         + "; ".join(differences[:5])
                         + (f"; and {len(differences) - 5} more" if len(differences) > 5 else "")
                         + "); compare evaluations of the same environment keys")
    if a.shape != b.shape or not np.array_equal(a["seed"], b["seed"]):
        raise UsageError(f"{path_a} and {path_b} did not play the same episodes (their episode "
                         f"seeds differ: {a.shape[0]} and {b.shape[0]} episodes); evaluate both "
                         "with the same eval.episodes and run.seed")
    print(f"A = {path_a}\nB = {path_b}")
    print(format_rows(comparison_rows(a, b, metrics)))


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        description="Paired comparison of two uavmarl evaluations over the same episode seeds.",
        epilog="Exit code 2 for a missing or unreadable file, one without /eval/episodes, "
               "different episode seeds, or an unknown metric.")
    parser.add_argument("a", type=pathlib.Path, help="a result file with /eval/episodes")
    parser.add_argument("b", type=pathlib.Path, help="another, over the same episode seeds")
    parser.add_argument("--metrics", default=",".join(DEFAULT_METRICS),
                        help="comma-separated columns of /eval/episodes (default: %(default)s)")
    return parser.parse_args(argv)


def main(argv=None):
    arguments = parse_arguments(argv)
    metrics = [m for m in arguments.metrics.split(",") if m]
    return exit_code_of("compare_eval.py", run, arguments.a, arguments.b, metrics)


if __name__ == "__main__":
    sys.exit(main())
