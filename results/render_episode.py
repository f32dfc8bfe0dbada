#!/usr/bin/python3
"""Renders one recorded evaluation episode as an animation (GIF or MP4), for papers and talks.

Reads FILE.h5, written by `uavmarl eval --record K` (or a training run's final evaluation
with eval.record > 0): /scenario (grid size, depots and clinics with names and cells) and
/eval/trajectories/<episode> (per step the UAVs' cells and payloads, the final state, and
the table of every task of the episode); the step duration comes from the run's stored
configuration (`config`). Layout: results/README.md. One frame per recorded state, from
the reset (step 0) to the state after the last step:
  - the grid, depots (squares) and clinics (circles) labelled with their names;
  - every UAV with its payload and a trail of its last --trail cells;
  - every active task coloured by urgency (critical, urgent, standard): a dashed line from
    its depot while it waits, a solid one from the UAV that holds it, to its clinic; a task
    is active from its creation until it is delivered, or expires unclaimed (after its
    deadline step); the side panel lists them with the steps left to their deadlines;
  - the step, the mission time (steps of grid.cell_m / uav.speed_mps seconds, plus
    uav.service_s in a step with a pickup or delivery: core/env/RULES.md sections 1 and 4)
    and the deliveries so far.
Writes --out (default FILE's folder, <stem>-episode<K>.gif): a .gif with Pillow, an .mp4 with
ffmpeg; first under a temporary name, renamed when complete.

Exit codes: 0 on success; 2 for bad input (a missing or unreadable file, one without
recorded episodes, an episode that was not recorded, a bad option value, an output that is
not .gif or .mp4 or cannot be written, an .mp4 without ffmpeg on PATH); 1 if ffmpeg fails. Needs Debian's python3-h5py,
python3-matplotlib and python3-pil, and ffmpeg for .mp4 (scripts/setup.sh).
"""

import argparse
import os
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")  # headless: batch machines have no display

import matplotlib.animation as animation  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from result_file import (UsageError, config_value, exit_code_of, open_result,  # noqa: E402
                         read_config)

URGENCY = [("critical", "#d62728"), ("urgent", "#ff7f0e"), ("standard", "#1f77b4")]
# UAV colours: tab10 without the urgency colours' red, orange and blue, so that a UAV's
# trail is never mistaken for a task; they repeat beyond seven UAVs (the panel has the ids).
UAV_COLOURS = [plt.get_cmap("tab10")(k) for k in (4, 5, 6, 7, 8, 9, 2)]
WRITERS = {".gif": "pillow", ".mp4": "ffmpeg"}
EXIT_FAILED = 1


class RenderFailed(Exception):
    """The input was good but the writer failed; exit code 1."""


# ---------------------------------------------------------------------------- reading


class Episode:
    """What one frame needs, for every recorded state t = 0 .. steps (the last one is the
    final state, after the last step)."""

    def __init__(self, file, path, episode):
        group = recorded_group(file, path, episode)
        self.number = episode
        self.width = int(file["scenario"].attrs["grid_width"])
        self.height = int(file["scenario"].attrs["grid_height"])
        self.depots = facilities(file["scenario/depots"][:])
        self.clinics = facilities(file["scenario/clinics"][:])
        final = group["final_state"]
        self.positions = np.concatenate([group["positions"][:], final["positions"][:][None]])
        self.payload = np.concatenate([group["payload"][:], final["payload"][:][None]])
        self.tasks = group["tasks"][:]
        self.steps = len(self.positions) - 1
        self.seed = episode_seed(file, episode)
        self.mission_time_s = mission_times(read_config(file), self.tasks, self.steps)


def recorded_group(file, path, episode):
    if "eval/trajectories" not in file or len(file["eval/trajectories"]) == 0:
        raise UsageError(f"{path}: no recorded episodes (write some with uavmarl eval "
                         "--record K)")
    recorded = sorted(int(name) for name in file["eval/trajectories"])
    if episode not in recorded:
        raise UsageError(f"{path}: episode {episode} was not recorded; --episode must be one "
                         f"of {', '.join(map(str, recorded))}")
    group = file[f"eval/trajectories/{episode}"]
    for name in ("positions", "payload", "tasks", "final_state/positions",
                 "final_state/payload"):
        if name not in group:
            raise UsageError(f"{path}: /eval/trajectories/{episode} has no {name}")
    return group


def facilities(table):
    """(name, x, y) of each row of a /scenario table."""
    def text(value):
        return value.decode() if isinstance(value, bytes) else str(value)
    return [(text(row["name"]), int(row["x"]), int(row["y"])) for row in table]


def episode_seed(file, episode):
    if "eval/episodes" not in file:
        return "?"
    rows = file["eval/episodes"][:]
    match = rows[rows["episode"] == episode]
    if len(match) == 0:
        return "?"
    seed = match["seed"][0]
    return seed.decode() if isinstance(seed, bytes) else str(seed)


def mission_times(config, tasks, steps):
    """Mission time in s at each state t = 0 .. STEPS: the sum of the steps so far, each
    lasting dt, plus the service time when a UAV picked up or delivered in it."""
    step_s = (config_value(config, "grid", "cell_m", float)
              / config_value(config, "uav", "speed_mps", float))
    service_s = config_value(config, "uav", "service_s", float)
    serviced = np.zeros(steps + 1, dtype=bool)
    for column in ("picked_up", "delivered"):
        steps_done = tasks[column][(tasks[column] >= 1) & (tasks[column] <= steps)]
        serviced[steps_done] = True
    durations = np.where(serviced, step_s + service_s, step_s)
    durations[0] = 0.0  # the reset state: no step yet
    return np.cumsum(durations)


def active_tasks(tasks, t):
    """The tasks present in state t: created, not delivered, not expired unclaimed."""
    created = tasks["created"] <= t
    delivered = (tasks["delivered"] >= 0) & (tasks["delivered"] <= t)
    claimed = (tasks["picked_up"] >= 0) & (tasks["picked_up"] <= t)
    expired = ~claimed & (t > tasks["deadline"])
    return tasks[created & ~delivered & ~expired]


# ---------------------------------------------------------------------------- drawing


class Frames:
    """The figure and its artists, updated in place for each state."""

    def __init__(self, episode, trail_steps):
        self.e = episode
        self.trail_steps = trail_steps
        self.figure, (self.map, self.panel) = plt.subplots(
            1, 2, figsize=(10.5, 7.0), gridspec_kw={"width_ratios": [7, 3.5]})
        self.draw_grid()
        self.draw_facilities()
        fleet = self.e.positions.shape[1]
        self.colours = [UAV_COLOURS[i % len(UAV_COLOURS)] for i in range(fleet)]
        self.trails = [self.map.plot([], [], "-", color=self.colours[i], alpha=0.45,
                                     linewidth=2.0, zorder=3)[0] for i in range(fleet)]
        self.uavs = self.map.scatter(np.zeros(fleet), np.zeros(fleet), s=120, zorder=5,
                                     c=self.colours, edgecolors="black", linewidths=1.0)
        self.payloads = [self.map.text(0, 0, "", fontsize=6.5, ha="center", va="center",
                                       color="white", zorder=6, fontweight="bold")
                         for _ in range(fleet)]
        self.task_lines = []
        self.panel.axis("off")
        self.panel_text = self.panel.text(0.0, 1.0, "", va="top", ha="left", fontsize=8,
                                          family="monospace", transform=self.panel.transAxes)
        self.title = self.map.set_title("", fontsize=10)
        handles = [plt.Line2D([], [], color=colour, linewidth=2.5, label=name)
                   for name, colour in URGENCY]
        handles += [plt.Line2D([], [], color="grey", linestyle="--", label="waiting at depot"),
                    plt.Line2D([], [], color="grey", label="held by a UAV")]
        self.panel.legend(handles=handles, loc="lower left", fontsize=7.5, frameon=False,
                          title="tasks", title_fontsize=8, alignment="left")
        # Fixed margins, not tight_layout: every frame keeps the same geometry.
        self.figure.subplots_adjust(left=0.04, right=0.99, bottom=0.05, top=0.93, wspace=0.05)

    def draw_grid(self):
        axes = self.map
        axes.set_xlim(-0.5, self.e.width - 0.5)
        axes.set_ylim(-0.5, self.e.height - 0.5)  # y grows northwards, as on a map
        axes.set_aspect("equal")
        axes.set_xticks(np.arange(-0.5, self.e.width, 1.0), minor=True)
        axes.set_yticks(np.arange(-0.5, self.e.height, 1.0), minor=True)
        axes.set_xticks(range(0, self.e.width, 5))
        axes.set_yticks(range(0, self.e.height, 5))
        axes.grid(which="minor", color="#e4e4e4", linewidth=0.5)
        axes.tick_params(which="both", length=0, labelsize=7)

    def draw_facilities(self):
        for name, x, y in self.e.depots:
            self.map.scatter([x], [y], marker="s", s=190, color="#555555", zorder=2)
            self.map.annotate(name, (x, y), xytext=(7, 6), textcoords="offset points",
                              fontsize=7, fontweight="bold", zorder=7)
        for name, x, y in self.e.clinics:
            self.map.scatter([x], [y], marker="o", s=150, facecolor="white",
                             edgecolor="#2ca02c", linewidth=2.0, zorder=2)
            self.map.annotate(name, (x, y), xytext=(7, -9), textcoords="offset points",
                              fontsize=6.5, color="#1b6e1b", zorder=7)

    def update(self, t):
        e = self.e
        cells = spread_shared_cells(e.positions[t])
        self.uavs.set_offsets(cells)
        first = max(0, t - self.trail_steps)
        for i, trail in enumerate(self.trails):
            trail.set_data(e.positions[first:t + 1, i, 0], e.positions[first:t + 1, i, 1])
            self.payloads[i].set_position(cells[i])
            self.payloads[i].set_text(str(int(e.payload[t, i])))
        for line in self.task_lines:
            line.remove()
        active = active_tasks(e.tasks, t)
        self.task_lines = [self.task_line(task, t) for task in active]
        delivered = int(np.sum((e.tasks["delivered"] >= 0) & (e.tasks["delivered"] <= t)))
        self.title.set_text(f"episode {e.number} (seed {e.seed}): step {t}/{e.steps}, "
                            f"mission time {e.mission_time_s[t]:.0f} s, {delivered} delivered")
        self.panel_text.set_text(self.panel_lines(active, t))
        return [self.uavs, self.title, self.panel_text, *self.trails, *self.payloads,
                *self.task_lines]

    def task_line(self, task, t):
        clinic = self.e.clinics[int(task["target"])]
        held = 0 <= task["picked_up"] <= t and task["holder"] >= 0
        start = (self.e.positions[t, int(task["holder"])] if held
                 else self.e.depots[int(task["source"])][1:])
        colour = URGENCY[int(task["urgency"])][1]
        return self.map.plot([start[0], clinic[1]], [start[1], clinic[2]], color=colour,
                             linestyle="-" if held else "--", linewidth=2.0 if held else 1.3,
                             alpha=0.9, zorder=4)[0]

    def panel_lines(self, active, t):
        lines = ["UAV  cell     payload", *[
            f"{i:>3}  ({x:>2},{y:>2})  {int(self.e.payload[t, i]):>4}"
            for i, (x, y) in enumerate(self.e.positions[t])], "", f"active tasks: {len(active)}"]
        for task in sorted(active, key=lambda k: (int(k["urgency"]), int(k["deadline"]))):
            left = int(task["deadline"]) - t
            where = (f"UAV {int(task['holder'])}" if 0 <= task["picked_up"] <= t
                     else "waiting")
            clinic = self.e.clinics[int(task["target"])][0]
            lines.append(f"#{int(task['id']):<3} {URGENCY[int(task['urgency'])][0]:<8} "
                         f"{left:>3} steps left" + (" (late)" if left < 0 else ""))
            lines.append(f"     {where} -> {clinic[:24]}")
        return "\n".join(lines)


def spread_shared_cells(cells, radius=0.3):
    """UAV positions for drawing: UAVs that share a cell sit on a small circle around its
    centre, so that each one stays visible."""
    drawn = cells.astype(float)
    groups = {}
    for i, cell in enumerate(map(tuple, cells)):
        groups.setdefault(cell, []).append(i)
    for members in groups.values():
        if len(members) < 2:
            continue
        for k, i in enumerate(members):
            angle = 2.0 * np.pi * k / len(members)
            drawn[i] += radius * np.array([np.cos(angle), np.sin(angle)])
    return drawn


# ---------------------------------------------------------------------------- writing


def frame_states(steps, every):
    """The states drawn: every EVERY-th from the reset, and always the final one."""
    states = list(range(0, steps + 1, every))
    if states[-1] != steps:
        states.append(steps)
    return states


def writer_for(out, fps):
    kind = WRITERS.get(out.suffix.lower())
    if kind is None:
        raise UsageError(f"--out {out}: the name must end in .gif or .mp4")
    if not animation.writers.is_available(kind):
        raise UsageError(f"--out {out}: writing .mp4 needs ffmpeg on PATH (Debian: apt-get "
                         "install ffmpeg, as scripts/setup.sh does), or write a .gif")
    # h264 by that name: matplotlib then rounds the frame to even pixel sizes, which the
    # encoder's yuv420p needs, and picks yuv420p, which every player reads.
    return animation.PillowWriter(fps=fps) if kind == "pillow" else animation.FFMpegWriter(
        fps=fps, codec="h264")


def write_animation(episode, out, fps, every, dpi, trail_steps):
    writer = writer_for(out, fps)
    # The writers choose the format by the suffix, so the temporary name keeps it.
    partial = out.with_name(f".{out.stem}.partial{out.suffix}")
    frames = Frames(episode, trail_steps)
    states = frame_states(episode.steps, every)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        with writer.saving(frames.figure, str(partial), dpi):
            for t in states:
                frames.update(t)
                writer.grab_frame()
        os.replace(partial, out)
    except OSError as error:
        raise UsageError(f"--out {out}: cannot write it ({error})") from error
    except subprocess.CalledProcessError as error:
        raise RenderFailed(f"{out}: ffmpeg failed (exit {error.returncode})") from error
    finally:
        try:
            partial.unlink(missing_ok=True)
        except OSError:  # its folder could not be made: there is no partial file
            pass
        plt.close(frames.figure)
    return len(states)


# ---------------------------------------------------------------------------- command line


def whole_number(low, high=None):
    def parse(text):
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a whole number")
        if value < low or (high is not None and value > high):
            allowed = f"{low}..{high}" if high is not None else f">= {low}"
            raise argparse.ArgumentTypeError(f"{value} is out of range (allowed: {allowed})")
        return value
    return parse


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        description="Render one recorded episode of a uavmarl evaluation file as a GIF or "
                    "MP4: grid, depots and clinics, UAVs with payload and trail, tasks by "
                    "urgency, step and mission time.",
        epilog="Record episodes with `uavmarl eval --record K`. Exit code 2 for a bad file, "
               "an episode that was not recorded or a bad option.")
    parser.add_argument("file", type=pathlib.Path, help="an evaluation result (.h5)")
    parser.add_argument("--episode", type=whole_number(0), default=0,
                        help="which recorded episode (default 0)")
    parser.add_argument("--out", type=pathlib.Path, default=None,
                        help="output .gif or .mp4 (default: <stem>-episode<K>.gif beside FILE)")
    parser.add_argument("--fps", type=whole_number(1, 60), default=5,
                        help="frames per second (1..60, default 5)")
    parser.add_argument("--every", type=whole_number(1), default=1,
                        help="draw every N-th step (default 1; the final state always)")
    parser.add_argument("--dpi", type=whole_number(20, 600), default=100,
                        help="resolution, dots per inch of a 10.5 x 7 inch figure (default 100)")
    parser.add_argument("--trail", type=whole_number(0), default=8,
                        help="steps of each UAV's trail (default 8)")
    return parser.parse_args(argv)


def run(arguments):
    path = arguments.file
    with open_result(path) as file:
        try:
            episode = Episode(file, path, arguments.episode)
        except (KeyError, ValueError) as error:
            reason = error.args[0] if isinstance(error, KeyError) and error.args else error
            raise UsageError(f"{path}: not a uavmarl evaluation file ({reason})") from error
    out = arguments.out
    if out is None:
        stem = path.name[:-3] if path.name.endswith(".h5") else path.name
        out = path.parent / f"{stem}-episode{arguments.episode}.gif"
    count = write_animation(episode, out, arguments.fps, arguments.every, arguments.dpi,
                            arguments.trail)
    print(f"read episode {episode.number} ({episode.steps} steps, mission time "
          f"{episode.mission_time_s[-1]:.1f} s) from {path}")
    print(f"wrote {out} ({count} frames)")


def main(argv=None):
    try:
        return exit_code_of("render_episode.py", run, parse_arguments(argv))
    except RenderFailed as error:
        print(f"render_episode.py: {error}", file=sys.stderr)
        return EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
