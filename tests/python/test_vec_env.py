"""uavmarl.VecEnv: numpy arrays owned by the C++ side, written in place (the same memory
every step), actions as int8 or int64, auto-reset, seeds and threads."""

import tracemalloc
import unittest

import numpy as np

import uavmarl

import support


def address(array):
    return array.__array_interface__["data"][0]


def random_actions(rng, envs):
    return rng.integers(0, 5, size=(envs.num_envs, envs.num_agents), dtype=np.int8)


def run(envs, steps, rng_seed):
    """Steps ENVS with random actions; returns every step's rewards and observations and
    the metrics of every finished episode, keyed by episode index."""
    rng = np.random.default_rng(rng_seed)
    rewards, observations, finished = [], [], {}
    for _ in range(steps):
        envs.step(random_actions(rng, envs))
        rewards.append(envs.rewards.copy())
        observations.append(envs.observations.copy())
        for k in envs.done_envs():
            m = envs.episode_metrics(k)
            finished[m["episode"]] = m
    return np.array(rewards), np.array(observations), finished


class Buffers(unittest.TestCase):
    def setUp(self):
        self.envs = uavmarl.VecEnv(6, support.tiny_config(), seed=1)

    def test_shapes_and_types(self):
        envs = self.envs
        self.assertEqual((envs.num_envs, envs.num_agents, envs.observation_size), (6, 2, 30))
        self.assertEqual(envs.observations.shape, (6, 2, 30))
        self.assertEqual(envs.observations.dtype, np.float32)
        self.assertEqual(envs.rewards.shape, (6, 2))
        self.assertEqual(envs.rewards.dtype, np.float32)
        for flags in (envs.terminated, envs.truncated):
            self.assertEqual((flags.shape, flags.dtype), ((6,), np.bool_))
        self.assertEqual(envs.final_observations.shape, (6, 2, 30))
        self.assertEqual(envs.episodes.tolist(), list(range(6)))
        self.assertEqual(envs.single_observation_space.shape, (30,))
        self.assertEqual(envs.single_action_space.n, 5)
        self.assertEqual(envs.possible_agents, ["uav_0", "uav_1"])

    def test_step_writes_the_same_memory_and_returns_the_same_objects(self):
        envs = self.envs
        arrays = (envs.observations, envs.rewards, envs.terminated, envs.truncated)
        addresses = [address(a) for a in arrays]
        rng = np.random.default_rng(0)
        first = envs.step(random_actions(rng, envs))
        before = envs.observations.copy()
        for _ in range(250):  # past the 100-step time-out: auto-resets happen in between
            result = envs.step(random_actions(rng, envs))
            self.assertIs(result, first)
        for given, returned in zip(arrays, result):
            self.assertIs(given, returned)
        self.assertEqual([address(a) for a in result], addresses)
        self.assertFalse(np.array_equal(before, envs.observations))  # written in place
        self.assertIs(envs.reset(), envs.observations)
        self.assertEqual(address(envs.observations), addresses[0])
        for a in arrays + (envs.final_observations,):
            self.assertFalse(a.flags.writeable)
            self.assertFalse(a.flags.owndata)

    def test_stepping_allocates_no_python_memory(self):
        # tracemalloc sees every Python object and numpy buffer: a step that made a new
        # array, a copy or a tuple would raise the peak above where it started.
        envs = uavmarl.VecEnv(8, support.tiny_config(), seed=2)
        rng = np.random.default_rng(1)
        tables = {dtype: rng.integers(0, 5, size=(64, 8, 2)).astype(dtype)
                  for dtype in (np.int8, np.int64)}
        policy = uavmarl.Policy.heuristic("random")
        out = np.zeros((8, 2), np.int8)
        for dtype, table in tables.items():
            rows = [table[t] for t in range(len(table))]  # the views, made beforehand
            for actions in rows:
                envs.step(actions)
            tracemalloc.start()
            try:
                start, _ = tracemalloc.get_traced_memory()
                for _ in range(4):  # 256 steps, through several auto-resets
                    for actions in rows:
                        envs.step(actions)
                for _ in range(64):
                    envs.step(policy.act_env(envs, out=out))
                current, peak = tracemalloc.get_traced_memory()
            finally:
                tracemalloc.stop()
            self.assertLess(peak - start, 160, dtype)  # bytes: the loops' iterators, no array
            self.assertLessEqual(current, start + 64, dtype)

    def test_views_keep_the_buffers_alive(self):
        envs = uavmarl.VecEnv(2, support.tiny_config(), seed=3)
        observations = envs.observations
        expected = observations.copy()
        del envs
        np.testing.assert_array_equal(observations, expected)

    def test_int8_int64_and_other_layouts_give_the_same_steps(self):
        runs = []
        for cast in (lambda a: a, lambda a: a.astype(np.int64), lambda a: a.astype(np.int32),
                     lambda a: np.asfortranarray(a.astype(np.int64)), lambda a: a.tolist()):
            envs = uavmarl.VecEnv(3, support.tiny_config(), seed=2)
            rng = np.random.default_rng(5)
            rewards = []
            for _ in range(120):
                envs.step(cast(random_actions(rng, envs)))
                rewards.append(envs.rewards.copy())
            runs.append(np.array(rewards))
        for other in runs[1:]:
            np.testing.assert_array_equal(runs[0], other)

    def test_bad_actions_are_refused_before_any_environment_steps(self):
        envs = self.envs
        before = envs.observations.copy()
        actions = np.zeros((6, 2), np.int64)
        actions[4, 1] = 5
        with self.assertRaisesRegex(ValueError, "actions\\[4, 1\\] = 5 is not an action"):
            envs.step(actions)
        actions[4, 1] = -2
        with self.assertRaisesRegex(ValueError, "actions\\[4, 1\\] = -2"):
            envs.step(actions)
        with self.assertRaisesRegex(ValueError, "shape \\(2, 6\\); expected \\(6, 2\\)"):
            envs.step(np.zeros((2, 6), np.int8))
        with self.assertRaisesRegex(TypeError, "integer"):
            envs.step(np.zeros((6, 2), np.float32))
        np.testing.assert_array_equal(envs.observations, before)
        self.assertEqual(envs.state_of_uavs(0)["step"], 0)
        with self.assertRaisesRegex(IndexError, "environment 6"):
            envs.state_of_uavs(6)

    def test_bad_construction_is_refused(self):
        with self.assertRaisesRegex(ValueError, "num_envs"):
            uavmarl.VecEnv(0, support.tiny_config())
        with self.assertRaisesRegex(ValueError, "threads"):
            uavmarl.VecEnv(2, support.tiny_config(), threads=-1)
        with self.assertRaisesRegex(ValueError, "seed: -1; allowed: integer >= 0"):
            uavmarl.VecEnv(2, support.tiny_config(), seed=-1)
        with self.assertRaisesRegex(ValueError, "num_envs: 2.5"):
            uavmarl.VecEnv(2.5, support.tiny_config())
        with self.assertRaisesRegex(TypeError, "config"):
            uavmarl.VecEnv(2, "tiny.ini")


class AutoReset(unittest.TestCase):
    def test_a_finished_episode_leaves_its_last_observation_and_starts_the_next(self):
        config = support.tiny_config(mission__max_steps=7)
        envs = uavmarl.VecEnv(3, config, seed=4)
        single = uavmarl.ParallelEnv(config)
        rng = np.random.default_rng(8)
        history = []
        for t in range(7):
            actions = random_actions(rng, envs)
            history.append(actions)
            envs.step(actions)
            if t < 6:
                self.assertFalse(envs.truncated.any() or envs.terminated.any())
        self.assertTrue(envs.truncated.all())
        self.assertEqual(sorted(envs.done_envs().tolist()), [0, 1, 2])
        self.assertEqual(envs.episodes.tolist(), [3, 4, 5])  # k + E
        # The same episode alone: its last observation is final_observations, and the
        # next episode's first observation is what observations holds now.
        for k in range(3):
            single.reset(seed=4, options={"episode": k})
            for actions in history:
                observations, rewards, _, truncations, infos = single.step(
                    {a: actions[k, i] for i, a in enumerate(single.possible_agents)})
            np.testing.assert_array_equal(envs.final_observations[k],
                                          np.stack(list(observations.values())))
            np.testing.assert_array_equal(envs.rewards[k], np.float32(list(rewards.values())))
            support.assert_same_metrics(self, envs.episode_metrics(k), infos["uav_0"]["episode"])
            first, _ = single.reset(options={"episode": k + 3})
            np.testing.assert_array_equal(envs.observations[k], np.stack(list(first.values())))
        self.assertEqual(envs.episode_seeds[1], uavmarl.episode_seed(4, 4))


class Determinism(unittest.TestCase):
    def test_the_same_seed_gives_the_same_steps_whatever_the_threads(self):
        one = run(uavmarl.VecEnv(8, support.tiny_config(), seed=11, threads=1), 230, 2)
        two = run(uavmarl.VecEnv(8, support.tiny_config(), seed=11, threads=2), 230, 2)
        np.testing.assert_array_equal(one[0], two[0])
        np.testing.assert_array_equal(one[1], two[1])
        self.assertEqual(sorted(one[2]), sorted(two[2]))
        for episode in one[2]:
            support.assert_same_metrics(self, one[2][episode], two[2][episode])
        self.assertEqual(len(one[2]), 16)  # two time-outs of 100 steps in every environment
        other = run(uavmarl.VecEnv(8, support.tiny_config(), seed=12, threads=1), 230, 2)
        self.assertFalse(np.array_equal(one[0], other[0]))

    def test_reset_starts_over(self):
        envs = uavmarl.VecEnv(4, support.tiny_config(), seed=5)
        first = run(envs, 50, 3)
        envs.reset()
        np.testing.assert_array_equal(run(envs, 50, 3)[0], first[0])
        envs.reset(seed=6)
        self.assertEqual(envs.seed, 6)
        self.assertEqual(envs.episode_seeds[0], uavmarl.episode_seed(6, 0))


class OneCallerAtATime(unittest.TestCase):
    def test_a_call_while_another_holds_the_vecenv_is_refused(self):
        # A second caller arrives while the first is inside step(): here deterministically,
        # from the actions' own __array__, which step() reads while it holds the VecEnv.
        envs = uavmarl.VecEnv(2, support.tiny_config(), seed=1)
        zeros = np.zeros((2, envs.num_agents), dtype=np.int8)
        refusals = []

        class Reentrant:
            def __array__(self, dtype=None):
                for call in (lambda: envs.step(zeros), lambda: envs.reset(3)):
                    try:
                        call()
                    except RuntimeError as error:
                        refusals.append(str(error))
                return zeros

        envs.step(Reentrant())
        self.assertEqual(len(refusals), 2)
        self.assertIn("in use by another Python thread", refusals[0])
        reference = uavmarl.VecEnv(2, support.tiny_config(), seed=1)
        reference.step(zeros)
        np.testing.assert_array_equal(envs.observations, reference.observations)
        envs.step(zeros)  # free again once the first call returned


if __name__ == "__main__":
    unittest.main()
