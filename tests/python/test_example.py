"""experiments/python/train_torch_ppo.py end to end: PPO in PyTorch on uavmarl.VecEnv, on
the tiny world for a fixed budget of 60,000 UAV actions (deterministic: fixed seeds, one
torch thread), beats the registered random policy on the same evaluation episodes."""

import json
import os
import subprocess
import sys
import unittest

import support

SCRIPT = os.path.join(support.SOURCE_DIR, "experiments", "python", "train_torch_ppo.py")


def run_example(*args):
    done = subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


class TrainTorchPpo(unittest.TestCase):
    def test_a_short_run_beats_random_play(self):
        code, out, err = run_example(
            "--config", support.TINY_INI, "--set", f"scenario.file={support.TINY_SCENARIO}",
            "--agent-steps", "60000", "--eval-episodes", "50", "--seed", "0", "--json")
        self.assertEqual(code, 0, out + err)
        result = json.loads(out.strip().splitlines()[-1])
        self.assertEqual(result["agent_steps"], 29 * 2048)  # whole iterations within budget
        random, trained = result["random"], result["trained"]
        # Random play earns about -260 there and delivers almost nothing
        # (tests/algorithms/tiny_world.h); the margins leave room for other CPUs' rounding.
        self.assertLess(random["return"], -150)
        self.assertGreater(trained["return"], random["return"] + 150, out)
        self.assertGreater(trained["delivered"], random["delivered"] + 2, out)
        self.assertGreater(trained["success"], random["success"], out)
        self.assertIn("random", out)
        self.assertIn("trained", out)

    def test_bad_keys_and_budgets_are_refused(self):
        code, _, err = run_example("--set", "fleet.sise=3", "--agent-steps", "10")
        self.assertEqual(code, 2)
        self.assertIn("unknown key 'fleet.sise'", err)
        code, _, err = run_example("--num-envs", "0")
        self.assertEqual(code, 2)
        self.assertIn("--num-envs", err)


if __name__ == "__main__":
    unittest.main()
