#!/usr/bin/python3
"""Draws the paper's figures and a markdown table from a folder of uavmarl results.

Reads every cell file of a results folder (results/<experiment>/, as written by
`uavmarl train`, `uavmarl eval` or `uavmarl sweep`): one HDF5 file per run, whose root
attributes `algorithm` and `config` (the run's whole configuration as INI text) say which
cell it is (fleet.size, tasks.arrival_rate, run.seed), `/train/curve` holds the learning
curve of a training run and `/eval/summary` the means and 95% intervals of its evaluation.
`sweep.h5` and unfinished files (*.partial, *.ckpt) are skipped: everything is read from the
cell files themselves.

Writes into --out (default FOLDER/figures):
  training_time.png   training wall time per algorithm and fleet size (grouped bars)
  learning_curves.png episode return against agent steps, one panel per fleet size
  mission_time.png    evaluation mission time against fleet size
  success_rate.png    evaluation success rate against fleet size
  table.md            one row per algorithm x fleet size x arrival rate x swept axis
A figure that has nothing to show (no training runs, say) is not written, and says so.

Swept axes: a key (other than fleet.size, tasks.arrival_rate and the run.* keys: the seed,
threads, output) whose value differs between two files of one algorithm, fleet size and
arrival rate is an axis (`--axis ppo.lr=1e-3,3e-4` of `uavmarl sweep`, or two runs with
different settings in one folder): it becomes a column of the table and a part of every
series' label, and files are averaged over seeds only, never over an axis.

Error bars: a cell with one seed shows the 95% interval that uavmarl computed over its
evaluation episodes; a cell with several seeds shows the 95% interval of the mean over seeds
(Student's t). Learning curves are the mean over seeds with a min-max band.

Exit codes: 0 on success; 2 for a folder without cell files or with unreadable ones.
Needs Debian's python3-h5py, python3-pandas and python3-matplotlib (scripts/setup.sh).
"""

import argparse
import configparser
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # headless: batch machines have no display

import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from result_file import (UsageError, config_value, exit_code_of, read_config,  # noqa: E402
                         root_attr)

CELL_KEY = ["algorithm", "fleet", "arrival_rate"]
# Evaluation metrics of /eval/summary that the figures and the table show: name -> label.
METRICS = {
    "success": "success rate",
    "mission_time_s": "mission time (s)",
    "episode_return": "episode return",
}
# Two-sided 95% quantiles of Student's t for 1..30 degrees of freedom; 1.96 beyond.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
        2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
        2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


# ---------------------------------------------------------------------------- reading


def cell_files(folder):
    """The cell files of a results folder: *.h5 but sweep.h5 (NAME.h5.partial and
    NAME.h5.ckpt do not end in .h5)."""
    if not folder.is_dir():
        raise UsageError(f"{folder}: not a folder")
    files = sorted(p for p in folder.glob("*.h5") if p.name != "sweep.h5" and p.is_file())
    if not files:
        raise UsageError(f"{folder}: no result files (*.h5 written by uavmarl train, eval or "
                         "sweep; sweep.h5, *.partial and *.ckpt are not cell files)")
    return files


def read_curve(file):
    """The learning curve as a frame, or None for a run that did not train."""
    if "train/curve" not in file:
        return None
    return pd.DataFrame(file["train/curve"][:])


def read_summary(file):
    """The means and 95% intervals of /eval/summary, or None for a run without evaluation."""
    if "eval/summary" not in file:
        return None
    attrs = file["eval/summary"].attrs
    summary = {"episodes": int(attrs["episodes"]), "checkpoint": str(attrs.get("checkpoint", ""))}
    for metric in METRICS:
        summary[f"{metric}_mean"] = float(attrs[f"{metric}_mean"])
        summary[f"{metric}_low"] = float(attrs[f"{metric}_ci95_low"])
        summary[f"{metric}_high"] = float(attrs[f"{metric}_ci95_high"])
    return summary


def read_cell(path):
    """One result file: its cell key, learning curve and evaluation summary."""
    with h5py.File(path, "r") as file:
        config = read_config(file)
        cell = {
            "file": path.name,
            "settings": {f"{section}.{key}": value for section in config.sections()
                         for key, value in config.items(section)},
            "algorithm": root_attr(file, "algorithm"),
            "fleet": config_value(config, "fleet", "size", int),
            "arrival_rate": config_value(config, "tasks", "arrival_rate", float),
            "seed": config_value(config, "run", "seed", int),
            "curve": read_curve(file),
        }
        summary = read_summary(file)
    curve = cell["curve"]
    trained = curve is not None and len(curve) > 0
    cell["training_s"] = float(curve["wall_s"].iloc[-1]) if trained else math.nan
    cell.update(summary or {"episodes": 0, "checkpoint": ""})
    # A heuristic: evaluated without a checkpoint, nothing trained (drawn dashed).
    cell["heuristic"] = curve is None and cell["checkpoint"] == ""
    return cell


def read_cells(files):
    """Every cell file, or a UsageError that names each file that could not be read."""
    cells, errors = [], []
    for path in files:
        try:
            cells.append(read_cell(path))
        except (OSError, KeyError, ValueError, configparser.Error) as error:
            reason = error.args[0] if isinstance(error, KeyError) and error.args else error
            errors.append(f"  {path}: {reason}")
    if errors:
        raise UsageError("unreadable result files:\n" + "\n".join(errors))
    return pd.DataFrame(cells)


# ---------------------------------------------------------------------------- aggregating


def t975(degrees_of_freedom):
    return T975[degrees_of_freedom - 1] if degrees_of_freedom <= len(T975) else 1.96


def mean_and_interval(rows, metric):
    """Mean of `metric` over the seeds of one cell and its 95% interval: the file's own
    interval over episodes for one seed, Student's t over the seeds' means for several."""
    rows = rows.dropna(subset=[f"{metric}_mean"])
    if rows.empty:
        return math.nan, math.nan, math.nan
    if len(rows) == 1:
        row = rows.iloc[0]
        return row[f"{metric}_mean"], row[f"{metric}_low"], row[f"{metric}_high"]
    means = rows[f"{metric}_mean"].to_numpy()
    half = t975(len(means) - 1) * means.std(ddof=1) / math.sqrt(len(means))
    return means.mean(), means.mean() - half, means.mean() + half


def is_pooled_key(key):
    """Keys that never make an axis: the cell's own columns and the run.* keys (the seed is
    averaged over by design; threads, output and progress say how a run ran)."""
    return key.startswith("run.") or key in ("fleet.size", "tasks.arrival_rate")


def swept_axes(cells):
    """The keys whose values differ between files of one algorithm x fleet x arrival rate,
    in sorted order; each file's value of each becomes a column of CELLS (text, "-" where a
    file's configuration lacks the key)."""
    axes = set()
    for _, group in cells.groupby(CELL_KEY, sort=True):
        keys = set().union(*(settings.keys() for settings in group["settings"]))
        for key in keys:
            if is_pooled_key(key):
                continue
            if len({settings.get(key) for settings in group["settings"]}) > 1:
                axes.add(key)
    axes = sorted(axes)
    for key in axes:
        cells[key] = [settings.get(key, "-") for settings in cells["settings"]]
    return axes


def aggregate(cells, axes):
    """One row per algorithm x fleet size x arrival rate x value of each axis, over seeds."""
    rows = []
    for key, group in cells.groupby(CELL_KEY + axes, sort=True):
        row = dict(zip(CELL_KEY + axes, key))
        row["seeds"] = group["seed"].nunique()
        row["heuristic"] = bool(group["heuristic"].all())
        row["episodes"] = int(group["episodes"].sum())
        for metric in METRICS:
            row[f"{metric}_mean"], row[f"{metric}_low"], row[f"{metric}_high"] = (
                mean_and_interval(group, metric))
        training = group["training_s"].dropna()
        row["training_s"] = training.mean() if len(training) else math.nan
        row["training_min_s"] = training.min() if len(training) else math.nan
        row["training_max_s"] = training.max() if len(training) else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def series_label(algorithm, arrival_rate, several_rates, axes=(), values=()):
    label = f"{algorithm}, λ = {arrival_rate:g}" if several_rates else algorithm
    for key, value in zip(axes, values):
        label += f", {key} = {value}"
    return label


def series(table, axes):
    """(label, rows) per algorithm, value of each axis and, when the folder has several,
    arrival rate."""
    several_rates = table["arrival_rate"].nunique() > 1
    for key, rows in table.groupby(["algorithm", "arrival_rate"] + axes, sort=True):
        algorithm, rate, values = key[0], key[1], key[2:]
        yield series_label(algorithm, rate, several_rates, axes, values), rows.sort_values("fleet")


# ---------------------------------------------------------------------------- figures


def save(figure, path, written):
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    written.append(path)


def plot_training_time(table, axes_keys, path, written, skipped):
    trained = table.dropna(subset=["training_s"])
    if trained.empty:
        skipped.append(f"{path.name} (no training runs)")
        return
    fleets = sorted(trained["fleet"].unique())
    groups = list(series(trained, axes_keys))
    width = 0.8 / len(groups)
    figure, axes = plt.subplots(figsize=(7, 4.5))
    for k, (label, rows) in enumerate(groups):
        x = np.array([fleets.index(f) for f in rows["fleet"]]) + (k - (len(groups) - 1) / 2) * width
        error = [rows["training_s"] - rows["training_min_s"],
                 rows["training_max_s"] - rows["training_s"]]
        axes.bar(x, rows["training_s"], width, yerr=error, capsize=3, label=label)
    axes.set_xticks(range(len(fleets)), [str(f) for f in fleets])
    axes.set_xlabel("fleet size N (UAVs)")
    axes.set_ylabel("training wall time (s)")
    axes.set_title("Training time per algorithm and fleet size\n(mean over seeds, bars: min-max)")
    axes.legend(title="algorithm")
    axes.grid(axis="y", alpha=0.3)
    save(figure, path, written)


def mean_curve(curves):
    """Mean and min-max of several seeds' curves on the steps of the shortest one."""
    curves = [c.dropna(subset=["episode_return_mean"]) for c in curves]
    curves = [c for c in curves if len(c)]
    if not curves:
        return None
    reach = min(c["agent_steps"].iloc[-1] for c in curves)
    shortest = min(curves, key=lambda c: c["agent_steps"].iloc[-1])
    steps = shortest["agent_steps"].to_numpy(dtype=float)
    steps = steps[steps <= reach]
    values = np.array([np.interp(steps, c["agent_steps"], c["episode_return_mean"])
                       for c in curves])
    return steps, values.mean(axis=0), values.min(axis=0), values.max(axis=0), len(curves)


def plot_learning_curves(cells, axes_keys, path, written, skipped):
    trained = cells[cells["curve"].notna()]
    if trained.empty:
        skipped.append(f"{path.name} (no training runs)")
        return
    fleets = sorted(trained["fleet"].unique())
    several_rates = trained["arrival_rate"].nunique() > 1
    figure, panels = plt.subplots(1, len(fleets), figsize=(5.5 * len(fleets), 4.5), squeeze=False)
    for axes, fleet in zip(panels[0], fleets):
        runs = trained[trained["fleet"] == fleet]
        for key, group in runs.groupby(["algorithm", "arrival_rate"] + axes_keys, sort=True):
            algorithm, rate, values = key[0], key[1], key[2:]
            curve = mean_curve(list(group["curve"]))
            if curve is None:
                continue
            steps, mean, low, high, seeds = curve
            seeds_text = f"{seeds} seed" + ("s" if seeds > 1 else "")
            label = (f"{series_label(algorithm, rate, several_rates, axes_keys, values)} "
                     f"({seeds_text})")
            (line,) = axes.plot(steps, mean, label=label)
            if seeds > 1:
                axes.fill_between(steps, low, high, color=line.get_color(), alpha=0.2)
        axes.set_xlabel("agent steps (UAV actions)")
        axes.set_ylabel("episode return (iteration mean)")
        axes.set_title(f"N = {fleet} UAVs")
        axes.legend()
        axes.grid(alpha=0.3)
    figure.suptitle("Learning curves (mean over seeds, band: min-max)")
    save(figure, path, written)


def plot_against_fleet(table, axes_keys, metric, ylabel, title, path, written, skipped,
                       ylim=None):
    shown = table.dropna(subset=[f"{metric}_mean"])
    if shown.empty:
        skipped.append(f"{path.name} (no evaluations)")
        return
    figure, axes = plt.subplots(figsize=(7, 4.5))
    for label, rows in series(shown, axes_keys):
        mean = rows[f"{metric}_mean"]
        error = [mean - rows[f"{metric}_low"], rows[f"{metric}_high"] - mean]
        heuristic = rows["heuristic"].all()
        axes.errorbar(rows["fleet"], mean, yerr=error, marker="o", capsize=4, label=label,
                      linestyle="--" if heuristic else "-")
    if ylim is not None:
        axes.set_ylim(*ylim)
    axes.set_xticks(sorted(shown["fleet"].unique()))
    axes.set_xlabel("fleet size N (UAVs)")
    axes.set_ylabel(ylabel)
    axes.set_title(f"{title}\n(evaluation, error bars: 95% interval)")
    axes.legend(title="policy (dashed: heuristic)")
    axes.grid(alpha=0.3)
    save(figure, path, written)


# ---------------------------------------------------------------------------- table


def interval_text(row, metric, digits):
    mean, low, high = row[f"{metric}_mean"], row[f"{metric}_low"], row[f"{metric}_high"]
    if math.isnan(mean):
        return "–"
    return f"{mean:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def write_table(table, axes, folder, path, written):
    axis_head = "".join(f" {key} |" for key in axes)
    lines = [
        f"# Results of {folder}",
        "",
        "Evaluation means with their 95% interval (over episodes for one seed, over seeds "
        "for several); training time is the mean wall time of a training run.",
        "",
        "| algorithm | fleet | arrival rate |" + axis_head + " seeds | episodes | success rate "
        "| mission time (s) | episode return | training time (s) |",
        "|---|---:|---:|" + "---|" * len(axes) + "---:|---:|---:|---:|---:|---:|",
    ]
    for _, row in table.iterrows():
        training = "–" if math.isnan(row["training_s"]) else f"{row['training_s']:.2f}"
        lines.append(
            f"| {row['algorithm']} | {row['fleet']} | {row['arrival_rate']:g} |"
            + "".join(f" {row[key]} |" for key in axes) + f" {row['seeds']} "
            f"| {row['episodes']} | {interval_text(row, 'success', 3)} "
            f"| {interval_text(row, 'mission_time_s', 1)} "
            f"| {interval_text(row, 'episode_return', 2)} | {training} |")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    written.append(path)


# ---------------------------------------------------------------------------- main


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        description="Draw the paper's figures (PNG) and a markdown table from a folder of "
                    "uavmarl result files (results/<experiment>/).",
        epilog="Writes training_time.png, learning_curves.png, mission_time.png, "
               "success_rate.png and table.md. Exit code 2 for a folder without readable "
               "result files.")
    parser.add_argument("folder", type=pathlib.Path, help="results folder, e.g. results/paper")
    parser.add_argument("--out", type=pathlib.Path, default=None,
                        help="output folder (default: FOLDER/figures)")
    return parser.parse_args(argv)


def run(folder, out):
    cells = read_cells(cell_files(folder))
    axes = swept_axes(cells)
    table = aggregate(cells, axes)
    out.mkdir(parents=True, exist_ok=True)
    written, skipped = [], []
    plot_training_time(table, axes, out / "training_time.png", written, skipped)
    plot_learning_curves(cells, axes, out / "learning_curves.png", written, skipped)
    plot_against_fleet(table, axes, "mission_time_s", "mission time (s)",
                       "Mission time against fleet size",
                       out / "mission_time.png", written, skipped)
    plot_against_fleet(table, axes, "success", "success rate (fraction of episodes)",
                       "Success rate against fleet size", out / "success_rate.png", written,
                       skipped, ylim=(-0.05, 1.05))
    write_table(table, axes, folder, out / "table.md", written)
    print(f"read {len(cells)} result files from {folder}")
    if axes:
        print("swept axes (a column each, never averaged over): " + ", ".join(axes))
    for path in written:
        print(f"wrote {path}")
    for reason in skipped:
        print(f"skipped {reason}")


def main(argv=None):
    arguments = parse_arguments(argv)
    out = arguments.out if arguments.out is not None else arguments.folder / "figures"
    return exit_code_of("plot_sweep.py", run, arguments.folder, out)


if __name__ == "__main__":
    sys.exit(main())
