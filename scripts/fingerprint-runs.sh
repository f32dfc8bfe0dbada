#!/usr/bin/env bash
# Behaviour fingerprint: runs a fixed set of small runs (every algorithm's train, eval of
# each checkpoint, both heuristics, recording, a sweep) and prints one SHA-256 per HDF5
# dataset, without the attributes and datasets that name the build or the clock (version,
# commit, wall times, throughput). A restructuring that must not change behaviour prints the
# same lines before and after:
#   scripts/fingerprint-runs.sh BUILD_DIR OUT_DIR > before.txt   (on the old commit)
#   scripts/fingerprint-runs.sh BUILD_DIR OUT_DIR > after.txt    (on the new one)
#   diff before.txt after.txt
# Needs python3-h5py. Takes about two minutes on two cores.
set -euo pipefail
build=${1:?usage: fingerprint-runs.sh BUILD_DIR OUT_DIR}
out=${2:?usage: fingerprint-runs.sh BUILD_DIR OUT_DIR}
uavmarl="$build/uavmarl"
here=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out" && mkdir -p "$out"
common=(--quiet --threads 2 --config "$here/tests/algorithms/data/tiny.ini"
        --scenario.file "$here/tests/algorithms/data/tiny_scenario.csv")
for algo in ppo ppo-large ppo-lstm a2c appo impala mappo; do
  key=${algo//-/_}
  # Small batches so that 4000 steps make several updates; lock-step for the asynchronous
  # learners, whose free-running order depends on the scheduler.
  batch=(--"$key".train_batch_size 500)
  [[ $algo == a2c ]] && batch=(--a2c.rollout_fragment_length 50)
  "$uavmarl" train "${common[@]}" --algo "$algo" --train.env_steps 4000 \
    "${batch[@]}" --train.workers 2 --train.deterministic true \
    --eval.episodes 20 --out "$out/train-$algo.h5" >/dev/null
  "$uavmarl" eval "${common[@]}" --checkpoint "$out/train-$algo.h5" --episodes 20 \
    --out "$out/eval-$algo.h5" >/dev/null
done
for policy in greedy random; do
  "$uavmarl" eval --quiet --threads 2 --policy "$policy" --episodes 30 --record 2 \
    --out "$out/eval-$policy.h5" >/dev/null
done
# A long run of the simulator alone: 1000 episodes of 20 UAVs, every step's rules.
"$uavmarl" eval --quiet --threads 2 --policy random --fleet 20 --episodes 1000 \
  --out "$out/eval-random-long.h5" >/dev/null
"$uavmarl" sweep "${common[@]}" --algo ppo,greedy --fleet 2,3 --seeds 0-1 \
  --train.env_steps 1000 --ppo.train_batch_size 500 --train.workers 2 --eval.episodes 10 --out "$out/sweep" >/dev/null
/usr/bin/python3 - "$out" <<'PY'
import hashlib, os, sys
import h5py, numpy as np
# Names that hold the build or the clock, not behaviour.
SKIP = ("version", "commit", "wall", "elapsed", "per_s", "seconds_", "_time_wall", "created",
        "hostname", "cpu", "threads_used", "date", "wait_fraction")
def skipped(name):
    leaf = name.rsplit("/", 1)[-1].lower()
    return any(s in leaf for s in SKIP)
def as_bytes(values):
    values = np.asarray(values)
    if values.dtype == object:  # variable-length strings: their text, not their pointers
        return repr(values.tolist()).encode()
    return np.ascontiguousarray(values).tobytes()
def visit(path, f):
    def each(name, obj):
        if skipped(name):
            return
        if isinstance(obj, h5py.Dataset):
            data = obj[()]
            if obj.dtype.names:  # compound: hash field by field, skipping clock fields
                h = hashlib.sha256()
                for field in obj.dtype.names:
                    if not skipped(field):
                        h.update(field.encode()); h.update(as_bytes(data[field]))
                digest = h.hexdigest()
            else:
                digest = hashlib.sha256(as_bytes(data)).hexdigest()
            print(f"{path}:{name} {digest[:16]}")
    f.visititems(each)
root = sys.argv[1]
for dirpath, _, files in sorted(os.walk(root)):
    for fn in sorted(files):
        if fn.endswith(".h5"):
            p = os.path.join(dirpath, fn)
            with h5py.File(p, "r") as f:
                visit(os.path.relpath(p, root), f)
PY
