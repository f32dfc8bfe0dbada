#!/usr/bin/python3
"""Draws what learning did in one uavmarl training run, from its /train/curve.

Reads FILE.h5 (written by `uavmarl train`, or a train cell of `uavmarl sweep`), whose
/train/curve has one row per iteration, and writes into --out (default: FILE's folder):
  <stem>-reward-split.png  the return split by reward row (the columns reward_<row>_mean,
                           one line per row that is not zero throughout) with
                           episode_return_mean, against agent_steps
  <stem>-learner.png       one panel per learner diagnostic the file has (explained_variance,
                           clip_fraction, approx_kl, kl, grad_norm, entropy, value_loss,
                           value_target_mean, value_target_std, advantage_std, success_rate,
                           delivered_mean); algorithms log different ones, and the missing
                           ones are left out
A figure with nothing to show is not written, and says so. Prints the path of every PNG.

Exit codes: 0 on success; 2 for a file that is missing, is not HDF5 or has no learning curve.
Needs Debian's python3-h5py, python3-pandas and python3-matplotlib (scripts/setup.sh).
"""

import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # headless: batch machines have no display

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from result_file import UsageError, exit_code_of, open_result  # noqa: E402

# The reward rows of core/env/reward_rows.h, in their order.
REWARD_ROWS = ["delivery", "bonus", "early", "violation", "mortality", "proximity", "pickup",
               "claim", "distance_reduction", "progress", "refill", "depot_visit", "move_cost",
               "idle", "shaping"]
# Learner diagnostics, in the order of the panels: column -> label.
DIAGNOSTICS = {
    "explained_variance": "explained variance",
    "clip_fraction": "clip fraction",
    "approx_kl": "approx. KL",
    "kl": "KL",
    "grad_norm": "gradient norm (before clipping)",
    "entropy": "entropy",
    "value_loss": "value loss",
    "value_target_mean": "value target mean",
    "value_target_std": "value target std",
    "advantage_std": "advantage std",
    "success_rate": "success rate",
    "delivered_mean": "deliveries per episode",
}


def read_curve(path):
    """/train/curve of PATH as a frame with at least one row."""
    try:
        with open_result(path) as file:
            if "train/curve" not in file:
                raise UsageError(f"{path}: no /train/curve (not a result of uavmarl train?)")
            curve = pd.DataFrame(file["train/curve"][:])
    except OSError as error:
        raise UsageError(f"{path}: unreadable as HDF5 ({error})") from error
    if curve.empty:
        raise UsageError(f"{path}: /train/curve has no iterations")
    return curve


def x_axis(curve):
    """Agent steps (each UAV action counts once), else the iteration number."""
    for column, label in (("agent_steps", "agent steps"), ("iteration", "iteration")):
        if column in curve.columns:
            return curve[column].to_numpy(dtype=float), label
    return np.arange(len(curve), dtype=float), "iteration"


def present(curve, column):
    """The column as floats, or None when it is missing or has no finite value."""
    if column not in curve.columns:
        return None
    values = pd.to_numeric(curve[column], errors="coerce").to_numpy(dtype=float)
    return values if np.isfinite(values).any() else None


def save(figure, path, written):
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    written.append(path)


def plot_reward_split(curve, title, path, written, skipped):
    x, xlabel = x_axis(curve)
    rows = {}
    for row in REWARD_ROWS:
        values = present(curve, f"reward_{row}_mean")
        if values is not None and np.nanmax(np.abs(values)) > 0.0:
            rows[row] = values
    total = present(curve, "episode_return_mean")
    if not rows and total is None:
        skipped.append(f"{path.name} (no reward_<row>_mean or episode_return_mean columns)")
        return
    figure, axes = plt.subplots(figsize=(9, 5.5))
    palette = plt.get_cmap("tab20")  # the dark half first, then the light one: 20 colours
    for k, (row, values) in enumerate(rows.items()):
        axes.plot(x, values, label=row, color=palette((2 * k) % 20 + (2 * k) // 20),
                  linewidth=1.4)
    if total is not None:
        axes.plot(x, total, label="episode return", color="black", linewidth=2.4)
    axes.axhline(0.0, color="grey", linewidth=0.6)
    axes.set_xlabel(xlabel)
    axes.set_ylabel("return per episode (mean over the iteration's episodes)")
    axes.set_title(f"{title}: the return split by reward row")
    axes.grid(alpha=0.3)
    axes.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    save(figure, path, written)


def plot_learner(curve, title, path, written, skipped):
    x, xlabel = x_axis(curve)
    panels = [(label, values) for column, label in DIAGNOSTICS.items()
              if (values := present(curve, column)) is not None]
    if not panels:
        skipped.append(f"{path.name} (none of {', '.join(DIAGNOSTICS)})")
        return
    columns = min(3, len(panels))
    rows = (len(panels) + columns - 1) // columns
    figure, grid = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.0 * rows + 0.6),
                                squeeze=False, sharex=True)
    for k, axes in enumerate(grid.flat):
        if k >= len(panels):
            axes.set_visible(False)
            continue
        label, values = panels[k]
        axes.plot(x, values, color="tab:blue", linewidth=1.4)
        axes.set_title(label, fontsize=10)
        axes.grid(alpha=0.3)
        if k >= len(panels) - columns:
            axes.set_xlabel(xlabel)
    figure.suptitle(f"{title}: learner diagnostics per iteration")
    save(figure, path, written)


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        description="Draw the return split by reward row and the learner diagnostics (PNG) "
                    "of one uavmarl training result file.",
        epilog="Writes <stem>-reward-split.png and <stem>-learner.png. Exit code 2 for a "
               "missing or unreadable file or one without /train/curve.")
    parser.add_argument("file", type=pathlib.Path, help="a result of uavmarl train (.h5)")
    parser.add_argument("--out", type=pathlib.Path, default=None,
                        help="output folder (default: the file's folder)")
    return parser.parse_args(argv)


def run(path, out):
    curve = read_curve(path)
    stem = path.name[:-3] if path.name.endswith(".h5") else path.name
    out.mkdir(parents=True, exist_ok=True)
    written, skipped = [], []
    plot_reward_split(curve, stem, out / f"{stem}-reward-split.png", written, skipped)
    plot_learner(curve, stem, out / f"{stem}-learner.png", written, skipped)
    print(f"read {len(curve)} iterations from {path}")
    for figure in written:
        print(f"wrote {figure}")
    for reason in skipped:
        print(f"skipped {reason}")


def main(argv=None):
    arguments = parse_arguments(argv)
    out = arguments.out if arguments.out is not None else arguments.file.parent
    return exit_code_of("plot_train.py", run, arguments.file, out)


if __name__ == "__main__":
    sys.exit(main())
