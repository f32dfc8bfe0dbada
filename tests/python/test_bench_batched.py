"""experiments/python/bench_batched.py end to end on small budgets: it reads `uavmarl bench
env`'s /bench table (the throughput row of N = 8 on one thread, among the phase rows of the
same N), times uavmarl.VecEnv beside it, and prints both and their ratio. It once stopped
with "measured no N = 8" when bench env added its phase rows; a script that parses another
command's output breaks unseen unless a test runs it."""

import os
import re
import subprocess
import sys
import unittest

import support

SCRIPT = os.path.join(support.SOURCE_DIR, "experiments", "python", "bench_batched.py")


class BenchBatched(unittest.TestCase):
    def test_a_short_run_prints_both_figures_and_their_ratio(self):
        done = subprocess.run(
            [sys.executable, SCRIPT, "--uavmarl", support.BINARY, "--steps", "100", "--repeats",
             "1", "--rounds", "1", "--envs", "4"], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        native = re.search(r"bench env \(C\+\+, 1 thread\): +([0-9,]+) agent-steps/s", done.stdout)
        python = re.search(r"uavmarl.VecEnv \(Python\): +([0-9,]+) agent-steps/s", done.stdout)
        self.assertIsNotNone(native, done.stdout)
        self.assertIsNotNone(python, done.stdout)
        self.assertGreater(int(native.group(1).replace(",", "")), 0)
        self.assertGreater(int(python.group(1).replace(",", "")), 0)
        self.assertRegex(done.stdout, r"ratio of the medians: [0-9.]+")

    def test_a_fleet_bench_env_does_not_measure_is_named(self):
        done = subprocess.run(
            [sys.executable, SCRIPT, "--uavmarl", support.BINARY, "--fleet", "5", "--steps", "50",
             "--repeats", "1", "--rounds", "1", "--envs", "2"], capture_output=True, text=True)
        self.assertNotEqual(done.returncode, 0)
        self.assertIn("measured no N = 5", done.stdout + done.stderr)


if __name__ == "__main__":
    unittest.main()
