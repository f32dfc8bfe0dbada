"""Whether two uavmarl result files hold the same results, bit for bit.

Walks both files: the same groups and datasets, each with the same type, shape and bytes
(a table field by field), and the same attributes with the same values. Excluded, because
they record how, when and where a run happened rather than what it computed:

  root attributes   created_utc (when), hostname (which node), command_line (a Slurm
                    task's carries --shard I/N and --threads), threads (results do not
                    depend on it), resumed_by and resumed_at_iteration (written only by a
                    resumed run: the record of the resume, checked by the caller)
  root `config`     compared without the keys that say how a run runs (run.threads,
                    run.quiet, run.log_every, run.out), the keys the sweep itself ignores
                    when it compares configurations (core/sweep/config_difference.cpp)
  wall times        the attribute wall_s (of /eval/summary and /train/checkpoint/loop) and
                    the table fields wall_s, samples_per_s (/train/curve) and eval_wall_s,
                    train_wall_s (sweep.h5's cells)
"""

import h5py
import numpy as np

IGNORED_ROOT_ATTRIBUTES = {"created_utc", "hostname", "command_line", "threads", "resumed_by",
                           "resumed_at_iteration"}
HOW_IT_RUNS_KEYS = {"run.threads", "run.quiet", "run.log_every", "run.out"}
IGNORED_ATTRIBUTES = {"wall_s"}
IGNORED_FIELDS = {"wall_s", "samples_per_s", "eval_wall_s", "train_wall_s"}


def config_without_how_it_runs(text):
    """The INI text of a `config` attribute without the HOW_IT_RUNS_KEYS lines."""
    kept, section = [], ""
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("[") and stripped.endswith("]"):
            section = stripped[1:-1]
        elif "=" in stripped and not stripped.startswith(("#", ";")):
            key = stripped.split("=", 1)[0].strip()
            if f"{section}.{key}" in HOW_IT_RUNS_KEYS:
                continue
        kept.append(line)
    return "\n".join(kept)


def same_values(a, b):
    """Bit-identical arrays (NaN equals NaN of the same bits); text compared as text."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind == "O":
        return a.tolist() == b.tolist()
    return a.tobytes() == b.tobytes()


def attribute_differences(name, a, b, is_root):
    differences = []
    ignored = (IGNORED_ROOT_ATTRIBUTES if is_root else set()) | IGNORED_ATTRIBUTES
    keys_a = set(a.attrs) - ignored
    keys_b = set(b.attrs) - ignored
    if keys_a != keys_b:
        differences.append(f"{name}: attributes {sorted(keys_a ^ keys_b)} in only one file")
    for key in sorted(keys_a & keys_b):
        x, y = a.attrs[key], b.attrs[key]
        if is_root and key == "config":
            x, y = config_without_how_it_runs(str(x)), config_without_how_it_runs(str(y))
            if x != y:
                differences.append(f"{name}: attribute config differs")
        elif not same_values(x, y):
            differences.append(f"{name}: attribute {key} is {x!r} and {y!r}")
    return differences


def dataset_differences(name, a, b):
    if a.dtype != b.dtype or a.shape != b.shape:
        return [f"{name}: {a.dtype} {a.shape} and {b.dtype} {b.shape}"]
    x, y = a[()], b[()]
    if a.dtype.names is None:
        return [] if same_values(x, y) else [f"{name}: values differ"]
    return [f"{name}: field {field} differs" for field in a.dtype.names
            if field not in IGNORED_FIELDS and not same_values(x[field], y[field])]


def differences(path_a, path_b):
    """Every difference between the files PATH_A and PATH_B outside the exclusions above,
    as readable lines (empty: the same results)."""
    found = []
    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        names_a, names_b = [], []
        a.visit(names_a.append)
        b.visit(names_b.append)
        if sorted(names_a) != sorted(names_b):
            found.append(f"objects in only one file: {sorted(set(names_a) ^ set(names_b))}")
        found += attribute_differences("/", a, b, is_root=True)
        for name in sorted(set(names_a) & set(names_b)):
            x, y = a[name], b[name]
            if isinstance(x, h5py.Dataset) != isinstance(y, h5py.Dataset):
                found.append(f"{name}: a dataset in one file, a group in the other")
                continue
            if isinstance(x, h5py.Dataset):
                found += dataset_differences(name, x, y)
            found += attribute_differences(name, x, y, is_root=False)
    return found
