"""uavmarl.ParallelEnv: PettingZoo's parallel API (dicts keyed uav_0 ...), its spaces, the
end of an episode, refused actions, and episodes that are a pure function of the seed."""

import unittest

import numpy as np

import uavmarl

import support


def play(env, seed, rng_seed, steps=None):
    """Plays one episode with uniform random actions; returns the rewards and the last info."""
    observations, _ = env.reset(seed=seed)
    rng = np.random.default_rng(rng_seed)
    rewards, info, t = [], None, 0
    while env.agents and (steps is None or t < steps):
        actions = {a: env.action_space(a).sample(rng) for a in env.agents}
        observations, reward, _, _, infos = env.step(actions)
        rewards.append([reward[a] for a in env.possible_agents])
        info = infos
        t += 1
    return np.array(rewards), info


class Api(unittest.TestCase):
    def setUp(self):
        self.env = uavmarl.ParallelEnv(support.tiny_config())

    def test_agents_and_spaces(self):
        env = self.env
        self.assertEqual(env.possible_agents, ["uav_0", "uav_1"])
        self.assertEqual(env.agents, [])  # until reset
        self.assertEqual(env.max_num_agents, 2)
        box = env.observation_space("uav_1")
        self.assertIsInstance(box, uavmarl.Box)
        # 27 + 3 (N - 1) floats (core/env/RULES.md section 7)
        self.assertEqual(box.shape, (30,))
        self.assertEqual(box.dtype, np.float32)
        # True bounds from the layout (core/env/observation_bounds.h): own x in [0, 9/10]
        # on the 10 x 10 grid, offsets within +-9/10, fractions in [0, 1].
        self.assertEqual((box.low[0], box.high[0]), (0.0, np.float32(9) * np.float32(0.1)))
        self.assertEqual((box.low[5], box.high[5]), (-box.high[0], box.high[0]))
        self.assertEqual((box.low[2], box.high[2]), (0.0, 1.0))
        space = env.action_space("uav_0")
        self.assertIsInstance(space, uavmarl.Discrete)
        self.assertEqual(space.n, 5)
        self.assertEqual(space.sample(np.random.default_rng(3)),
                         space.sample(np.random.default_rng(3)))
        self.assertTrue(space.contains(4) and not space.contains(5) and not space.contains(1.5))
        with self.assertRaisesRegex(ValueError, "unknown agent 'uav_2'"):
            env.action_space("uav_2")
        observations, infos = env.reset(seed=1)
        for agent in env.possible_agents:
            self.assertTrue(box.contains(observations[agent]))
        self.assertEqual(set(infos), set(env.possible_agents))

    def test_reset_and_step_return_the_parallel_apis_dicts(self):
        env = self.env
        observations, infos = env.reset(seed=4)
        self.assertEqual(env.agents, env.possible_agents)
        self.assertEqual(observations["uav_0"].dtype, np.float32)
        self.assertEqual(observations["uav_0"].shape, (env.observation_size,))
        result = env.step({"uav_0": 3, "uav_1": np.int64(1)})
        self.assertEqual(len(result), 5)
        observations, rewards, terminations, truncations, infos = result
        for d in result:
            self.assertEqual(list(d), env.possible_agents)
        self.assertIsInstance(rewards["uav_0"], float)
        self.assertIs(terminations["uav_1"], False)
        self.assertIs(truncations["uav_1"], False)
        self.assertEqual(env.state_of_uavs()["step"], 1)
        # Observations are copies: the next step does not change them under the caller.
        kept = observations["uav_0"].copy()
        env.step({"uav_0": 0, "uav_1": 0})
        np.testing.assert_array_equal(observations["uav_0"], kept)

    def test_an_episode_ends_for_every_agent_with_its_metrics(self):
        env = self.env
        rewards, info = play(env, seed=2, rng_seed=0)
        self.assertEqual(env.agents, [])
        metrics = info["uav_0"]["episode"]
        self.assertIs(metrics, info["uav_1"]["episode"])
        self.assertEqual(metrics["steps"], len(rewards))
        self.assertEqual(metrics["steps"], 100)  # random play never finishes the tiny mission
        self.assertIs(metrics["truncated"], True)
        self.assertAlmostEqual(metrics["episode_return"], float(rewards.sum()), places=3)
        self.assertEqual(metrics["episode"], 0)
        self.assertEqual(metrics["seed"], uavmarl.episode_seed(2, 0))
        for column in ("delivered", "deaths", "mission_time_s", "reward_delivery", "on_time_rate"):
            self.assertIn(column, metrics)
        with self.assertRaisesRegex(RuntimeError, "reset"):
            env.step({"uav_0": 0, "uav_1": 0})

    def test_bad_actions_are_refused_and_change_nothing(self):
        env = self.env
        env.reset(seed=5)
        before = env.state_of_uavs()
        for actions, pattern in [({"uav_0": 0}, "no action for uav_1"),
                                 ({"uav_0": 0, "uav_1": 5}, "actions\\['uav_1'\\] = 5"),
                                 ({"uav_0": -1, "uav_1": 0}, "actions\\['uav_0'\\] = -1"),
                                 ({"uav_0": 0, "uav_1": 1.5}, "is not an action"),
                                 ({"uav_0": 0, "uav_1": "north"}, "is not an action"),
                                 ({"uav_0": 0, "uav_1": 0, "uav_7": 0}, "unknown agent 'uav_7'")]:
            with self.assertRaisesRegex(ValueError, pattern):
                env.step(actions)
        with self.assertRaises(TypeError):
            env.step([0, 0])
        after = env.state_of_uavs()
        self.assertEqual(after["step"], before["step"])
        np.testing.assert_array_equal(after["positions"], before["positions"])


class Seeds(unittest.TestCase):
    def test_the_same_seed_gives_the_same_episode(self):
        a, b = uavmarl.ParallelEnv(support.tiny_config()), uavmarl.ParallelEnv(support.tiny_config())
        ra, ia = play(a, seed=9, rng_seed=1)
        rb, ib = play(b, seed=9, rng_seed=1)
        np.testing.assert_array_equal(ra, rb)
        support.assert_same_metrics(self, ia["uav_0"]["episode"], ib["uav_0"]["episode"])
        rc, _ = play(b, seed=10, rng_seed=1)
        self.assertFalse(np.array_equal(ra, rc))

    def test_resets_walk_through_the_eval_episodes_of_the_seed(self):
        env = uavmarl.ParallelEnv(support.tiny_config())
        env.reset(seed=3)
        self.assertEqual((env.episode, env.episode_seed), (0, uavmarl.episode_seed(3, 0)))
        env.reset()
        self.assertEqual((env.episode, env.episode_seed), (1, uavmarl.episode_seed(3, 1)))
        env.reset(options={"episode": 40})
        self.assertEqual((env.episode, env.episode_seed), (40, uavmarl.episode_seed(3, 40)))
        env.reset()
        self.assertEqual(env.episode, 41)
        first = env.reset(seed=3)[0]
        self.assertEqual(env.episode, 0)
        np.testing.assert_array_equal(first["uav_0"], env.reset(seed=3)[0]["uav_0"])
        with self.assertRaisesRegex(ValueError, "episode"):
            env.reset(options={"episode": -1})
        # Seeds number episodes by int: a larger index is refused, not wrapped to episode 0.
        with self.assertRaisesRegex(ValueError, "beyond the last episode a seed gives"):
            env.reset(options={"episode": 2**32})
        with self.assertRaisesRegex(ValueError, "beyond the last episode a seed gives"):
            env.reset(options={"episode": 2**31})
        env.reset(options={"episode": 2**31 - 1})
        self.assertEqual(env.episode, 2**31 - 1)

    def test_the_default_seed_is_run_seed(self):
        env = uavmarl.ParallelEnv(support.tiny_config(run__seed=6))
        env.reset()
        self.assertEqual(env.episode_seed, uavmarl.episode_seed(6, 0))


if __name__ == "__main__":
    unittest.main()
