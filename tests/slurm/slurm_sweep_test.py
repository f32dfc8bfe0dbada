#!/usr/bin/python3
"""`uavmarl sweep` under a real Slurm: experiments/slurm/sweep-array.sbatch as a job array.

On a one-node cluster started here (tests/slurm/local_cluster.py) the test submits the
shipped job-array script over the 6-cell sweep of tests/slurm/tiny-sweep.ini as 3 array
tasks, and `--summarise` as a job that depends on the array. While task 0 trains PPO it
is requeued (`scontrol requeue`: SIGTERM, then the task goes back to the queue). Then:
  - every array task and the summary job completed, and the requeued task ran twice: its
    log shows uavmarl's clean stop on SIGTERM, then the resume from the checkpoint;
  - the resumed cell file records the resume (resumed_at_iteration, at least the
    checkpoint seen before the requeue), and no other cell has one;
  - sweep.h5 lists every cell as done;
  - every cell file and sweep.h5 equal, bit for bit, those of the same sweep run locally
    in one process (tests/slurm/same_results.py says what is left out of the comparison:
    times, host names, command lines);
and it prints each job's state, restarts and elapsed time (scontrol, and one jobcomp line
per run: without slurmdbd, sacct has no accounting to read).

Exit 77 (ctest SKIP_RETURN_CODE) when not root, when slurm-wlm/munge are not installed, or
when the daemons cannot start on this machine (printed with their log lines; set
UAVMARL_REQUIRE_SLURM=1 to make that a failure); any failure once the cluster is up exits 1
with the logs.
Usage: slurm_sweep_test.py --uavmarl BUILD/uavmarl --source REPOSITORY
"""

import argparse
import datetime
import os
import pathlib
import shlex
import subprocess
import sys
import time

import h5py

sys.dont_write_bytecode = True  # a test writes nothing into the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import local_cluster  # noqa: E402
import same_results  # noqa: E402

EXIT_SKIP = 77
TASKS = 3  # array tasks over the 6 cells: task I runs cells I and I + 3
REQUEUED_TASK = 0  # its cells: 0 (ppo, 2 UAVs, learning) and 3 (greedy, 3 UAVs)
REQUEUED_CELL = "ppo-n2-l0.2-s0.h5"
REQUEUE_AFTER_ITERATION = 10  # of 300: a real checkpoint (one every 5), far from the end
TIMEOUT_S = 200  # the whole Slurm part; ctest's TIMEOUT is longer


class Failure(Exception):
    pass


def log(text):
    print(text, flush=True)


def wait_for(what, condition, timeout_s, poll_s=0.2):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(poll_s)
    raise Failure(f"timed out after {timeout_s:.0f} s waiting for {what}")


def checkpoint_iteration(path):
    """The iteration of the checkpoint beside the result file PATH, -1 if there is none.
    The checkpoint is written whole and renamed into place, so it is never half there."""
    try:
        with h5py.File(f"{path}.ckpt", "r") as file:
            return int(file["train/checkpoint/loop"].attrs["iteration"])
    except (OSError, KeyError):
        return -1


def sweep_arguments(source):
    data = source / "tests"
    return ["--config", str(data / "algorithms/data/tiny.ini"),
            "--config", str(data / "slurm/tiny-sweep.ini"),
            "--scenario", str(data / "algorithms/data/tiny_scenario.csv"), "--log-every", "2"]


def submit(cluster, uavmarl, source, folder):
    """The array over the sweep and the summary job after it; their job ids."""
    script = source / "experiments/slurm/sweep-array.sbatch"
    arguments = sweep_arguments(source)
    array = cluster.run(["sbatch", "--parsable", f"--array=0-{TASKS - 1}", "--cpus-per-task=1",
                         str(script)] + arguments, cwd=folder).stdout.strip()
    summary = shlex.join([uavmarl, "sweep"] + arguments + ["--summarise"])
    summary_job = cluster.run(["sbatch", "--parsable", f"--dependency=afterany:{array}",
                               "--output=summary-%j.out", f"--wrap=exec {summary}"],
                              cwd=folder).stdout.strip()
    log(f"submitted array job {array} ({TASKS} tasks) and summary job {summary_job}")
    return array, summary_job


def requeue_mid_training(cluster, array, cell_path):
    task = f"{array}_{REQUEUED_TASK}"

    def training_far_enough():
        state = cluster.job(task).get("JobState")
        if state not in (None, "PENDING", "RUNNING"):
            raise Failure(f"task {task} ended ({state}) before it could be requeued")
        return state == "RUNNING" and checkpoint_iteration(cell_path) >= REQUEUE_AFTER_ITERATION

    wait_for(f"task {task} to run and checkpoint iteration {REQUEUE_AFTER_ITERATION}",
             training_far_enough, timeout_s=90)
    seen = checkpoint_iteration(cell_path)
    cluster.run(["scontrol", "requeue", task])
    log(f"requeued {task} at checkpoint iteration {seen}")
    # Slurm holds a requeued job for about two minutes (its BeginTime); a test need not wait.
    # The task passes through REQUEUED (being killed) before it is PENDING again.
    def pending_again():
        info = cluster.job(task)
        return info.get("JobState") == "PENDING" and info.get("Restarts", "0") != "0"
    wait_for(f"{task} back in the queue", pending_again, timeout_s=60)
    cluster.run(["scontrol", "update", f"JobId={task}", "StartTime=now"])
    return seen


def wait_for_jobs(cluster, jobs, timeout_s):
    def all_ended():
        return not cluster.run(["squeue", "-h", "-o", "%i"]).stdout.strip()
    wait_for(f"jobs {', '.join(jobs)} to end", all_ended, timeout_s, poll_s=0.5)


def job_report(cluster, array, summary_job):
    """Final state, restarts and elapsed time of each job, and each run from jobcomp."""
    jobs = [f"{array}_{t}" for t in range(TASKS)] + [summary_job]
    log(f"{'job':<10} {'state':<10} {'exit':<6} {'restarts':>8} {'elapsed':>9}")
    states = {}
    for job in jobs:
        info = cluster.job(job)
        states[job] = info
        log(f"{job:<10} {info.get('JobState', '?'):<10} {info.get('ExitCode', '?'):<6} "
            f"{info.get('Restarts', '?'):>8} {info.get('RunTime', '?'):>9}")
    log("runs (jobcomp, one line per run): job, how it ended, start, end, elapsed")
    for run in cluster.completions():
        name = run.get("JobId", "?")
        if run.get("ArrayJobId", "4294967294") not in ("", "4294967294"):
            name = f"{run['ArrayJobId']}_{run.get('ArrayTaskId')}"
        state = run.get("JobState", "?")
        state = "REQUEUED" if state == "PENDING" else state  # a run that ended in a requeue
        start, end = run.get("StartTime", "?"), run.get("EndTime", "?")
        log(f"  {name:<10} {state:<10} {start} {end} {elapsed_s(start, end):>4} s")
    return states


def elapsed_s(start, end):
    """Seconds between two Slurm timestamps (whole seconds, as Slurm keeps them)."""
    try:
        parse = lambda text: datetime.datetime.strptime(text, "%Y-%m-%dT%H:%M:%S")  # noqa: E731
        return f"{(parse(end) - parse(start)).total_seconds():.0f}"
    except ValueError:
        return "?"


def check_jobs(states, array, folder, seen):
    for job, info in states.items():
        if info.get("JobState") != "COMPLETED" or info.get("ExitCode") != "0:0":
            raise Failure(f"job {job}: {info.get('JobState')} exit {info.get('ExitCode')}")
    requeued = f"{array}_{REQUEUED_TASK}"
    if states[requeued].get("Restarts") != "1":
        raise Failure(f"{requeued} restarted {states[requeued].get('Restarts')} times, not 1")
    text = (folder / f"slurm-{array}_{REQUEUED_TASK}.out").read_text()
    for expected in ("restart 0", "DUE TO JOB REQUEUE", "sweep interrupted", "restart 1",
                     "resumed from its checkpoint at iteration"):
        if expected not in text:
            raise Failure(f"the log of {requeued} lacks '{expected}':\n{text}")
    resumed_at = int(text.split("resumed from its checkpoint at iteration ")[1].split()[0])
    if resumed_at < seen:
        raise Failure(f"{requeued} resumed at iteration {resumed_at}, before the checkpoint "
                      f"{seen} seen when it was requeued")
    return resumed_at


def check_cells(slurm, local, resumed_at):
    cells = sorted(p.name for p in local.glob("*.h5") if p.name != "sweep.h5")
    if len(cells) != 6 or sorted(p.name for p in slurm.glob("*.h5")) != sorted(cells + ["sweep.h5"]):
        raise Failure(f"cell files differ: {sorted(p.name for p in slurm.iterdir())} "
                      f"against {cells}")
    with h5py.File(slurm / "sweep.h5", "r") as file:
        statuses = [s.decode() for s in file["cells"]["status"]]
    if statuses != ["done"] * 6:
        raise Failure(f"sweep.h5 of the Slurm run lists {statuses}")
    for name in cells:
        with h5py.File(slurm / name, "r") as file:
            at = file.attrs.get("resumed_at_iteration")
        if (at is not None) != (name == REQUEUED_CELL) or (at is not None and at != resumed_at):
            raise Failure(f"{name}: resumed_at_iteration {at}, expected "
                          f"{resumed_at if name == REQUEUED_CELL else 'none'}")
    for name in cells + ["sweep.h5"]:
        found = same_results.differences(slurm / name, local / name)
        if found:
            raise Failure(f"{name} of the Slurm run differs from the local run:\n  "
                          + "\n  ".join(found))
        log(f"same as the local run: {name}")


def run_slurm_part(cluster, uavmarl, source, work):
    folder = work / "slurm"
    folder.mkdir()
    start = time.monotonic()
    cluster.env["UAVMARL"] = uavmarl
    try:
        array, summary_job = submit(cluster, uavmarl, source, folder)
        cell = folder / "results/default" / REQUEUED_CELL
        seen = requeue_mid_training(cluster, array, cell)
        wait_for_jobs(cluster, [array, summary_job], timeout_s=TIMEOUT_S)
        log(f"all jobs ended {time.monotonic() - start:.1f} s after the submission")
        states = job_report(cluster, array, summary_job)
    finally:
        for path in sorted(folder.glob("*.out")):
            log(f"--- {path.name}\n{path.read_text().rstrip()}")
    return check_jobs(states, array, folder, seen), folder / "results/default"


def run_local_sweep(uavmarl, source, work):
    folder = work / "local"
    folder.mkdir()
    command = [uavmarl, "sweep"] + sweep_arguments(source) + ["--threads", "2", "--quiet"]
    result = subprocess.run(command, cwd=folder, capture_output=True, text=True, timeout=300)
    if result.returncode != 0:
        raise Failure(f"the local sweep exited {result.returncode}:\n{result.stdout}"
                      f"{result.stderr}")
    return folder / "results/default"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--uavmarl", required=True, type=pathlib.Path)
    parser.add_argument("--source", required=True, type=pathlib.Path)
    arguments = parser.parse_args()
    # UAVMARL_REQUIRE_SLURM=1 (CI) turns every reason to skip into a failure.
    skip = 1 if os.environ.get("UAVMARL_REQUIRE_SLURM") == "1" else EXIT_SKIP
    if os.geteuid() != 0:
        print("SKIP: the Slurm test starts munged, slurmctld and slurmd, which needs root")
        return skip
    missing = local_cluster.missing_programs()
    if missing:
        print(f"SKIP: not installed: {' '.join(missing)} (Debian: slurm-wlm munge; "
              "scripts/setup.sh installs them)")
        return skip
    uavmarl = str(arguments.uavmarl.resolve())
    source = arguments.source.resolve()
    start = time.monotonic()
    cluster_manager = local_cluster.LocalCluster()
    try:
        cluster_manager.__enter__()
    except local_cluster.ClusterError as error:
        # The machine cannot run the daemons (a container without what slurmd needs, say):
        # that is the environment, not uavmarl, so the test reports what failed, with the
        # daemon's log lines, and skips, unless UAVMARL_REQUIRE_SLURM=1 asks for a failure.
        print(f"the one-node cluster did not start here: {error}", file=sys.stderr)
        print("SKIP: no Slurm cluster could start on this machine (see the log lines above)")
        return skip
    cluster = cluster_manager
    try:
        log(f"cluster up in {time.monotonic() - start:.1f} s: node {cluster.node}, "
            f"{cluster.cpus} CPUs, {cluster.conf}")
        try:
            resumed_at, slurm = run_slurm_part(cluster, uavmarl, source, cluster.scratch)
            log(f"task {REQUEUED_TASK} resumed {REQUEUED_CELL} at iteration {resumed_at}")
            local = run_local_sweep(uavmarl, source, cluster.scratch)
            check_cells(slurm, local, resumed_at)
        except (Failure, local_cluster.ClusterError):
            log(cluster.logs("slurmctld") + "\n" + cluster.logs("slurmd"))
            raise
    except (Failure, local_cluster.ClusterError) as error:
        print(f"FAILED: {error}", file=sys.stderr)
        return 1
    finally:
        cluster.__exit__(None, None, None)
    log(f"the whole test: {time.monotonic() - start:.1f} s")
    log("PASSED: every cell done under Slurm, bit-identical to the local sweep, the requeued "
        "task resumed from its checkpoint")
    return 0


if __name__ == "__main__":
    sys.exit(main())
