"""The same seed gives the same episodes as `uavmarl eval`: replaying the actions of the
trajectories `uavmarl eval --record` wrote gives the recorded positions, observations and
rewards step for step, in a ParallelEnv and in every environment of a VecEnv; and a policy
acting on a VecEnv of seed S gives the /eval/episodes rows of `uavmarl eval --seed S`."""

import unittest

import h5py
import numpy as np

import uavmarl

import support

SEED = 7
EPISODES = 6


def read_eval(path):
    """The /eval/episodes rows as dicts, and the recorded trajectories by episode."""
    with h5py.File(path, "r") as f:
        table = f["eval/episodes"][:]
        rows = [{name: table[name][i] for name in table.dtype.names} for i in range(len(table))]
        for row in rows:  # seeds are text there: a uint64 does not fit every reader
            row["seed"] = int(row["seed"].decode())
        trajectories = {}
        for name, group in f["eval/trajectories"].items():
            trajectories[int(name)] = {key: group[key][:] for key in
                                       ("positions", "actions", "rewards", "observations")}
            final = group["final_state"]
            trajectories[int(name)]["final_positions"] = final["positions"][:]
            trajectories[int(name)]["end"] = {a: bool(final.attrs[a])
                                              for a in ("terminated", "truncated", "success")}
    return rows, trajectories


def assert_row_matches(test, row, metrics):
    """An /eval/episodes row equals the metrics dict of the same episode, column by column
    (an undefined rate, NaN in the row, is None in the dict)."""
    for name, value in row.items():
        mine = metrics[name]
        if mine is None:
            test.assertTrue(np.isnan(value), name)
        else:
            test.assertEqual(mine, value.item() if hasattr(value, "item") else value, name)


class RecordedEpisodes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = support.ScratchDir()
        cls.results = {}
        # The tiny world's random play and the built-in Brussels world's greedy play.
        for name, args in (("random", support.TINY_ARGS + ["--policy", "random"]),
                           ("greedy", ["--policy", "greedy", "--fleet", "4"])):
            code, out, err = support.run_uavmarl(
                ["eval"] + args + ["--seed", str(SEED), "--episodes", str(EPISODES),
                                   "--record", str(EPISODES), "--quiet", "--out", name + ".h5"],
                cls.dir.path)
            assert code == 0, out + err
            cls.results[name] = read_eval(cls.dir.file(name + ".h5"))
        cls.configs = {"random": support.tiny_config(),
                       "greedy": uavmarl.make_config(overrides={"fleet": 4})}

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def replay_parallel(self, name):
        rows, trajectories = self.results[name]
        env = uavmarl.ParallelEnv(self.configs[name])
        for episode in range(EPISODES):
            recorded = trajectories[episode]
            if episode == 0:
                first, _ = env.reset(seed=SEED)
            else:
                first, _ = env.reset()  # the next eval episode
            np.testing.assert_array_equal(np.stack([first[a] for a in env.possible_agents]),
                                          recorded["observations"][0])
            self.assertEqual(env.episode_seed, rows[episode]["seed"])
            steps = len(recorded["actions"])
            for t in range(steps):
                state = env.state_of_uavs()
                np.testing.assert_array_equal(state["positions"], recorded["positions"][t])
                actions = {a: recorded["actions"][t, i] for i, a in enumerate(env.possible_agents)}
                observations, rewards, terms, truncs, infos = env.step(actions)
                np.testing.assert_array_equal(np.float32([rewards[a] for a in env.possible_agents]),
                                              recorded["rewards"][t])
                if t + 1 < steps:
                    np.testing.assert_array_equal(
                        np.stack([observations[a] for a in env.possible_agents]),
                        recorded["observations"][t + 1])
            self.assertEqual(env.agents, [])
            np.testing.assert_array_equal(env.state_of_uavs()["positions"],
                                          recorded["final_positions"])
            self.assertEqual(terms["uav_0"], recorded["end"]["terminated"])
            self.assertEqual(truncs["uav_0"], recorded["end"]["truncated"])
            assert_row_matches(self, rows[episode], infos["uav_0"]["episode"])

    def test_a_parallel_env_replays_random_play_on_the_tiny_world(self):
        self.replay_parallel("random")

    def test_a_parallel_env_replays_greedy_play_in_brussels(self):
        self.replay_parallel("greedy")

    def test_every_environment_of_a_vec_env_replays_its_eval_episode(self):
        for name in ("random", "greedy"):
            rows, trajectories = self.results[name]
            envs = uavmarl.VecEnv(3, self.configs[name], seed=SEED, threads=2)
            # Environment k plays episode k; step every one with its recording's actions
            # until all three have ended (an ended one repeats stays, which is harmless).
            horizon = max(len(trajectories[k]["actions"]) for k in range(3))
            ended = {}
            observations_seen = 0
            for t in range(horizon):
                actions = np.zeros((3, envs.num_agents), np.int8)
                for k in range(3):
                    recorded = trajectories[k]
                    if k in ended:
                        continue
                    np.testing.assert_array_equal(envs.state_of_uavs(k)["positions"],
                                                  recorded["positions"][t])
                    np.testing.assert_array_equal(envs.observations[k], recorded["observations"][t])
                    observations_seen += 1
                    actions[k] = recorded["actions"][t]
                envs.step(actions)
                for k in range(3):
                    if k not in ended:
                        np.testing.assert_array_equal(envs.rewards[k],
                                                      trajectories[k]["rewards"][t])
                for k in envs.done_envs():
                    if k not in ended:
                        ended[k] = envs.episode_metrics(k)
            self.assertEqual(sorted(ended), [0, 1, 2], name)
            for k in range(3):
                self.assertEqual(ended[k]["episode"], k)
                assert_row_matches(self, rows[k], ended[k])
            self.assertGreater(observations_seen, 3 * 50)

    def test_a_policy_on_a_vec_env_plays_the_eval_episodes(self):
        for name in ("random", "greedy"):
            rows, _ = self.results[name]
            policy = uavmarl.Policy.heuristic(name)
            envs = uavmarl.VecEnv(4, self.configs[name], seed=SEED)
            found = {}
            actions = np.zeros((4, envs.num_agents), np.int8)
            while len(found) < EPISODES:
                envs.step(policy.act_env(envs, out=actions))
                for k in envs.done_envs():
                    metrics = envs.episode_metrics(k)
                    if metrics["episode"] < EPISODES:
                        found[metrics["episode"]] = metrics
            for episode in range(EPISODES):
                assert_row_matches(self, rows[episode], found[episode])


if __name__ == "__main__":
    unittest.main()
