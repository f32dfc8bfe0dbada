"""uavmarl.Policy: a checkpoint `uavmarl train` wrote, loaded as `uavmarl eval --checkpoint`
loads it, acting on observations and on environments; on a VecEnv of seed S it plays the
episodes of `uavmarl eval --checkpoint --seed S`, most likely or sampled actions; heuristics
act through the environment; bad files get the CLI's messages."""

import os
import unittest

import h5py
import numpy as np

import uavmarl

import support

SEED = 3
EPISODES = 6
# Every built-in algorithm on the tiny world, a second or two each: serve once crashed on the
# checkpoint of every one of them while no test loaded more than two.
TRAIN = {
    "ppo": ["--algo", "ppo", "--ppo.hidden", "32,32", "--ppo.num_epochs", "2",
            "--ppo.train_batch_size", "500", "--train.env_steps", "3000"],
    "ppo-lstm": ["--algo", "ppo-lstm", "--ppo_lstm.hidden", "32", "--ppo_lstm.cell_size", "16",
                 "--ppo_lstm.num_epochs", "2", "--ppo_lstm.train_batch_size", "500",
                 "--train.env_steps", "2000"],
    "ppo-large": ["--algo", "ppo-large", "--ppo_large.hidden", "32,32", "--ppo_large.num_epochs",
                  "2", "--ppo_large.train_batch_size", "500", "--train.env_steps", "2000"],
    "mappo": ["--algo", "mappo", "--mappo.hidden", "32,32", "--mappo.num_epochs", "2",
              "--mappo.train_batch_size", "500", "--train.env_steps", "2000"],
    "a2c": ["--algo", "a2c", "--a2c.hidden", "32,32", "--train.env_steps", "2000"],
    "impala": ["--algo", "impala", "--impala.hidden", "32,32", "--impala.train_batch_size", "100",
               "--train.env_steps", "1000"],
    "appo": ["--algo", "appo", "--appo.hidden", "32,32", "--appo.train_batch_size", "100",
             "--train.env_steps", "1000"],
}
# The README's main job, its budget cut to one short iteration.
MAIN_JOB_INI = os.path.join(support.SOURCE_DIR, "experiments", "quick", "ppo-brussels.ini")


def eval_rows(path):
    with h5py.File(path, "r") as f:
        table = f["eval/episodes"][:]
    rows = [{name: table[name][i] for name in table.dtype.names} for i in range(len(table))]
    for row in rows:
        row["seed"] = int(row["seed"].decode())
    return rows


def play(policy, envs, episodes, deterministic=True):
    """The metrics of the first EPISODES eval episodes ENVS plays with POLICY.act_env."""
    found = {}
    while len(found) < episodes:
        envs.step(policy.act_env(envs, deterministic=deterministic))
        for k in envs.done_envs():
            metrics = envs.episode_metrics(k)
            if metrics["episode"] < episodes:
                found[metrics["episode"]] = metrics
    return [found[e] for e in range(episodes)]


def assert_rows(test, rows, played):
    for row, metrics in zip(rows, played):
        for name, value in row.items():
            value = value.item() if hasattr(value, "item") else value
            if isinstance(value, float) and np.isnan(value):  # undefined: None in the dict
                test.assertIsNone(metrics[name], name)
            else:
                test.assertEqual(metrics[name], value, f"episode {row['episode']}: {name}")


class Checkpoints(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = support.ScratchDir()
        cls.paths, cls.rows = {}, {}
        common = ["--train.workers", "2", "--train.envs_per_worker", "2", "--quiet"]
        for algo, args in TRAIN.items():
            path = cls.dir.file(algo + ".h5")
            code, out, err = support.run_uavmarl(
                ["train"] + support.TINY_ARGS + args + common + ["--episodes", "2", "--out", path],
                cls.dir.path)
            assert code == 0, out + err
            cls.paths[algo] = path
            for mode in ("most-likely", "stochastic"):
                extra = ["--stochastic"] if mode == "stochastic" else []
                out_path = cls.dir.file(f"{algo}-{mode}.h5")
                code, out, err = support.run_uavmarl(
                    ["eval"] + support.TINY_ARGS + ["--checkpoint", path, "--seed", str(SEED),
                                                    "--episodes", str(EPISODES), "--quiet",
                                                    "--out", out_path] + extra, cls.dir.path)
                assert code == 0, out + err
                cls.rows[algo, mode] = eval_rows(out_path)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_a_checkpoint_loads_with_its_own_configuration(self):
        policy = uavmarl.Policy.load(self.paths["ppo"])
        self.assertEqual(policy.name, "ppo")
        self.assertFalse(policy.reads_state)
        self.assertEqual((policy.fleet_size, policy.observation_size), (2, 30))
        rng = np.random.default_rng(0)
        one = rng.standard_normal((2, 30)).astype(np.float32)
        actions = policy.act(one)
        self.assertEqual((actions.shape, actions.dtype), ((2,), np.int8))
        self.assertTrue(np.all((actions >= 0) & (actions < 5)))
        batch = rng.standard_normal((5, 2, 30)).astype(np.float32)
        many = policy.act(batch)
        self.assertEqual(many.shape, (5, 2))
        for e in range(5):  # row by row the same as alone, and repeatable
            np.testing.assert_array_equal(many[e], policy.act(batch[e]))
        np.testing.assert_array_equal(policy.act(batch.astype(np.float64)), many)
        out = np.zeros((5, 2), np.int8)
        self.assertIs(policy.act(batch, out=out), out)
        np.testing.assert_array_equal(out, many)

    def test_most_likely_actions_play_the_eval_episodes(self):
        for algo in TRAIN:
            policy = uavmarl.Policy.load(self.paths[algo], support.tiny_config())
            envs = uavmarl.VecEnv(4, support.tiny_config(), seed=SEED)
            assert_rows(self, self.rows[algo, "most-likely"], play(policy, envs, EPISODES))

    def test_sampled_actions_play_the_stochastic_eval_episodes(self):
        for algo in TRAIN:
            policy = uavmarl.Policy.load(self.paths[algo])
            envs = uavmarl.VecEnv(3, support.tiny_config(), seed=SEED, threads=2)
            played = play(policy, envs, EPISODES, deterministic=False)
            assert_rows(self, self.rows[algo, "stochastic"], played)
            self.assertNotEqual([m["episode_return"] for m in played],
                                [r["episode_return"] for r in self.rows[algo, "most-likely"]])

    def test_the_main_jobs_checkpoint_plays_its_eval_episodes(self):
        path = self.dir.file("main-job.h5")
        code, out, err = support.run_uavmarl(
            ["train", "--config", MAIN_JOB_INI, "--train.env_steps", "2000",
             "--ppo.train_batch_size", "1000", "--episodes", "1", "--quiet", "--out", path],
            self.dir.path)
        self.assertEqual(code, 0, out + err)
        evaluated = self.dir.file("main-job-eval.h5")
        code, out, err = support.run_uavmarl(
            ["eval", "--config", MAIN_JOB_INI, "--checkpoint", path, "--seed", str(SEED),
             "--episodes", "2", "--quiet", "--out", evaluated], self.dir.path)
        self.assertEqual(code, 0, out + err)
        config = uavmarl.make_config(MAIN_JOB_INI)
        policy = uavmarl.Policy.load(path, config)
        self.assertEqual(policy.name, "ppo")
        envs = uavmarl.VecEnv(2, config, seed=SEED)
        assert_rows(self, eval_rows(evaluated), play(policy, envs, 2))

    def test_acting_on_observations_is_acting_on_the_environment(self):
        for algo in TRAIN:
            on_env = uavmarl.Policy.load(self.paths[algo])
            on_obs = uavmarl.Policy.load(self.paths[algo])
            envs = uavmarl.VecEnv(4, support.tiny_config(), seed=SEED)
            for _ in range(60):  # within the first episodes: rows start together
                expected = on_env.act_env(envs)
                np.testing.assert_array_equal(on_obs.act(envs.observations), expected)
                envs.step(expected)

    def test_a_parallel_env_gets_a_dict_of_actions(self):
        policy = uavmarl.Policy.load(self.paths["ppo"])
        env = uavmarl.ParallelEnv(support.tiny_config())
        observations, _ = env.reset(seed=SEED)
        actions = policy.act_env(env)
        self.assertEqual(list(actions), env.possible_agents)
        self.assertEqual([actions[a] for a in env.possible_agents],
                         policy.act(np.stack([observations[a] for a in env.possible_agents]))
                         .tolist())
        total = 0.0
        while env.agents:
            _, rewards, _, _, infos = env.step(policy.act_env(env))
            total += sum(rewards.values())
        self.assertAlmostEqual(infos["uav_0"]["episode"]["episode_return"], total, places=3)

    def test_bad_checkpoints_get_the_clis_messages(self):
        missing = self.dir.file("missing.h5")
        code, _, err = support.run_uavmarl(support_eval_args(missing), self.dir.path)
        self.assertEqual(code, 2)
        with self.assertRaises(ValueError) as raised:
            uavmarl.Policy.load(missing)
        self.assertEqual(str(raised.exception), support.cli_error(err))
        not_trained = self.dir.file("ppo-most-likely.h5")  # an evaluation, not a training run
        code, _, err = support.run_uavmarl(support_eval_args(not_trained), self.dir.path)
        with self.assertRaises(ValueError) as raised:
            uavmarl.Policy.load(not_trained, support.tiny_config())
        self.assertEqual(str(raised.exception), support.cli_error(err))
        self.assertIn("/train/checkpoint", str(raised.exception))
        text = self.dir.write("text.h5", "not hdf5\n")
        with self.assertRaisesRegex(ValueError, "not a readable HDF5 file"):
            uavmarl.Policy.load(text)

    def test_a_checkpoint_refuses_another_world(self):
        with self.assertRaisesRegex(ValueError, "fleet.size = 2 \\(here: 3\\)"):
            uavmarl.Policy.load(self.paths["ppo"], support.tiny_config(fleet__size=3))
        policy = uavmarl.Policy.load(self.paths["ppo"])
        with self.assertRaisesRegex(ValueError, "built for 2 UAVs and observations of 30"):
            policy.act(np.zeros((3, 33), np.float32))
        with self.assertRaisesRegex(ValueError, "built for 2 UAVs"):
            policy.act_env(uavmarl.VecEnv(2, support.tiny_config(fleet__size=3)))
        with self.assertRaisesRegex(ValueError, "shape \\(N, D\\) or \\(E, N, D\\)"):
            policy.act(np.zeros(30, np.float32))
        with self.assertRaisesRegex(ValueError, "out: expected"):
            policy.act(np.zeros((2, 30), np.float32), out=np.zeros(2, np.int64))


def support_eval_args(checkpoint):
    return ["eval"] + support.TINY_ARGS + ["--checkpoint", checkpoint, "--episodes", "1",
                                           "--quiet", "--out", "never.h5"]


class Heuristics(unittest.TestCase):
    def test_heuristics_act_on_environments_only(self):
        greedy = uavmarl.Policy.heuristic("greedy")
        self.assertTrue(greedy.reads_state)
        self.assertIsNone(greedy.fleet_size)
        with self.assertRaisesRegex(ValueError, "reads the environment's state"):
            greedy.act(np.zeros((2, 30), np.float32))
        envs = uavmarl.VecEnv(2, support.tiny_config(), seed=1)
        self.assertEqual(greedy.act_env(envs).shape, (2, 2))
        # It binds to the world it acts on: another fleet size works as well.
        bigger = uavmarl.VecEnv(2, support.tiny_config(fleet__size=3), seed=1)
        self.assertEqual(greedy.act_env(bigger).shape, (2, 3))
        with self.assertRaisesRegex(TypeError, "ParallelEnv or uavmarl.VecEnv"):
            greedy.act_env(object())

    def test_an_unknown_policy_names_the_registered_ones(self):
        with self.assertRaisesRegex(ValueError, "nope.*greedy, random"):
            uavmarl.Policy.heuristic("nope")
        self.assertEqual(uavmarl.policy_names(), ["greedy", "random"])
        self.assertIn("ppo", uavmarl.algorithm_names())


if __name__ == "__main__":
    unittest.main()
