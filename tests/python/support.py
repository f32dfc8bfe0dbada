"""What the Python module's tests share: where the build and the sources are (ctest sets
UAVMARL_BINARY and UAVMARL_SOURCE_DIR, tests/CMakeLists.txt), the tiny world of the
learning tests, and running the real `uavmarl` executable."""

import math
import os
import subprocess
import tempfile

import uavmarl

SOURCE_DIR = os.environ.get("UAVMARL_SOURCE_DIR",
                            os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY = os.environ.get("UAVMARL_BINARY", os.path.join(SOURCE_DIR, "build", "uavmarl"))

# tests/algorithms/data: 10 x 10 cells, 2 UAVs, 1 depot, 2 clinics, 5 deliveries to finish.
TINY_INI = os.path.join(SOURCE_DIR, "tests", "algorithms", "data", "tiny.ini")
TINY_SCENARIO = os.path.join(SOURCE_DIR, "tests", "algorithms", "data", "tiny_scenario.csv")
TINY_ARGS = ["--config", TINY_INI, "--scenario", TINY_SCENARIO]


def tiny_config(**overrides):
    """The tiny world as a Config, OVERRIDES given with underscores for dots
    (tasks__arrival_rate=0.3 -> tasks.arrival_rate)."""
    keys = {"scenario.file": TINY_SCENARIO}
    keys.update({k.replace("__", "."): v for k, v in overrides.items()})
    return uavmarl.make_config(ini=TINY_INI, overrides=keys)


def run_uavmarl(args, cwd):
    """Runs `uavmarl ARGS` in CWD; returns (exit code, stdout, stderr)."""
    done = subprocess.run([BINARY] + list(args), cwd=cwd, capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def cli_error(stderr):
    """The message of a `uavmarl: error: MESSAGE` line."""
    prefix = "uavmarl: error: "
    for line in stderr.splitlines():
        if line.startswith(prefix):
            return line[len(prefix):]
    raise AssertionError(f"no '{prefix}' line in: {stderr!r}")


class ScratchDir:
    """A temporary directory, removed with its contents."""

    def __init__(self):
        self._dir = tempfile.TemporaryDirectory(prefix="uavmarl-python-")
        self.path = self._dir.name

    def file(self, name):
        return os.path.join(self.path, name)

    def write(self, name, text):
        with open(self.file(name), "w") as f:
            f.write(text)
        return self.file(name)

    def cleanup(self):
        self._dir.cleanup()


def assert_same_metrics(test, a, b):
    """Two metrics dicts hold the same columns and values (an undefined rate is None in
    both; NaN, as a C++-side dict would hold it, is taken as equal to NaN)."""
    test.assertEqual(sorted(a), sorted(b))
    for key in a:
        same = a[key] == b[key] or (isinstance(a[key], float) and isinstance(b[key], float)
                                    and math.isnan(a[key]) and math.isnan(b[key]))
        test.assertTrue(same, f"{key}: {a[key]!r} != {b[key]!r}")
