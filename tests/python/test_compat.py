"""uavmarl as PettingZoo and Gymnasium expect it (plugins/python/README.md, "PettingZoo and
Gymnasium"): the spaces' protocol, the parallel API, seeded determinism, the last step,
observations inside true bounds, the global state, infos without NaN, copies and pickles.

The module has two modes (uavmarl/_compat.py): built on gymnasium and pettingzoo when they
are importable, on its own spaces and a plain base class when not. This file runs its
checks in the mode it finds, then runs itself again in the other one: with the stand-ins of
tests/python/standins/ on the path (a check of the documented protocol, not of the real
packages) when it found neither, with UAVMARL_NO_GYMNASIUM=1 when it found them. Where the
real packages are installed, RealPackages also runs PettingZoo's own test utilities."""

import copy
import os
import pickle
import subprocess
import sys
import unittest

import numpy as np

import uavmarl
from uavmarl import _compat

import protocol_checks as checks
import support

HERE = os.path.dirname(os.path.abspath(__file__))
STANDINS = os.path.join(HERE, "standins")
if _compat.gymnasium is None:
    MODE = "fallback"
elif getattr(_compat.gymnasium, "STANDIN", False):
    MODE = "standins"
else:
    MODE = "packages"
CHILD = os.environ.get("UAVMARL_COMPAT_TEST_CHILD") == "1"


def random_actions(seed):
    rng = np.random.default_rng(seed)
    return lambda env: {a: env.action_space(a).sample(rng) for a in env.agents}


def greedy_actions():
    greedy = uavmarl.Policy.heuristic("greedy")
    return lambda env: greedy.act_env(env)


def held_remaining_index(env):
    """Where the held task's remaining time is in an observation (core/env/RULES.md
    section 7: own 5, others 3 (N - 1), pending 9 k, then held: dx, dy, remaining)."""
    blocks = dict(part.split(" ", 1) for part in env.observation_layout.split("; ")
                  if part.startswith("held "))
    return int(blocks["held"].split(":")[0]) + 2


class Spaces(unittest.TestCase):
    def test_the_spaces_are_gymnasiums_where_it_is_importable(self):
        box, discrete = uavmarl.Box(0, 1, (3,)), uavmarl.Discrete(5)
        if MODE == "fallback":
            self.assertEqual(uavmarl.compatibility(), {"gymnasium": None, "pettingzoo": None})
            bases = [c.__name__ for c in type(box).__mro__[1:3]]
            self.assertEqual(bases, ["_FallbackBox", "_Space"])
        else:
            self.assertIsInstance(box, _compat.gymnasium.spaces.Box)
            self.assertIsInstance(discrete, _compat.gymnasium.spaces.Discrete)
            self.assertIsInstance(box, _compat.gymnasium.spaces.Space)
            self.assertEqual(uavmarl.compatibility()["gymnasium"], _compat.gymnasium.__version__)

    def test_seed_makes_the_spaces_own_samples_repeat(self):
        for make in (lambda: uavmarl.Discrete(5), lambda: uavmarl.Box(-1, 2, (4,))):
            a, b = make(), make()
            self.assertEqual(a.seed(7), 7)
            b.seed(7)
            draws = [a.sample() for _ in range(20)]
            self.assertTrue(checks.equivalent(draws, [b.sample() for _ in range(20)]))
            a.seed(7)
            self.assertTrue(checks.equivalent(draws, [a.sample() for _ in range(20)]))
            a.seed(8)
            self.assertFalse(checks.equivalent(draws, [a.sample() for _ in range(20)]))
            for x in draws:
                self.assertIn(x, a)

    def test_a_generator_or_seed_given_to_sample_is_used_instead(self):
        space = uavmarl.Discrete(5)
        space.seed(1)
        own = space.np_random.bit_generator.state
        given = [space.sample(np.random.default_rng(3)) for _ in range(5)]
        self.assertEqual(len(set(int(x) for x in given)), 1)
        self.assertEqual(space.sample(3), given[0])
        self.assertEqual(space.np_random.bit_generator.state, own)  # its own one untouched
        box = uavmarl.Box(-1, 1, (3,))
        np.testing.assert_array_equal(box.sample(np.random.default_rng(4)), box.sample(4))

    def test_discrete(self):
        space = uavmarl.Discrete(5)
        self.assertEqual((space.n, space.start, space.shape, space.dtype), (5, 0, (), np.int64))
        self.assertIsInstance(space.sample(), np.int64)
        for x in (0, 4, np.int64(3), np.int8(2)):
            self.assertTrue(space.contains(x), x)
        for x in (5, -1, 1.5, "1", np.array([1])):
            self.assertFalse(space.contains(x), x)
        space.seed(0)
        mask = np.array([0, 0, 1, 0, 0], dtype=np.int8)
        self.assertTrue(all(space.sample(mask) == 2 for _ in range(10)))
        self.assertEqual(space, uavmarl.Discrete(5))
        self.assertNotEqual(space, uavmarl.Discrete(4))
        self.assertNotEqual(space, uavmarl.Discrete(5, start=1))
        self.assertTrue(uavmarl.Discrete(3, start=1).contains(3))

    def test_box(self):
        box = uavmarl.Box(np.array([0, -1, -2], np.float32), np.array([1, 1, 2], np.float32))
        self.assertEqual((box.shape, box.dtype), ((3,), np.float32))
        self.assertEqual(box.sample().dtype, np.float32)
        self.assertTrue(box.contains(np.array([0.5, -1, 2], np.float32)))
        self.assertFalse(box.contains(np.array([1.5, 0, 0], np.float32)))
        self.assertFalse(box.contains(np.zeros(4, np.float32)))
        self.assertFalse(box.contains(np.zeros(3, np.float64)))  # float64 does not fit float32
        self.assertEqual(box, uavmarl.Box(box.low, box.high))
        self.assertNotEqual(box, uavmarl.Box(box.low, box.high + 1))
        self.assertNotEqual(box, uavmarl.Box(0, 1, (4,)))
        box.seed(2)
        self.assertTrue(all(box.contains(box.sample()) for _ in range(100)))

    def test_spaces_pickle_with_their_generators(self):
        for space in (uavmarl.Discrete(5), uavmarl.Box(-1, 1, (3,))):
            space.seed(5)
            space.sample()
            for twin in (pickle.loads(pickle.dumps(space)), copy.deepcopy(space)):
                self.assertEqual(twin, space)
                self.assertIs(type(twin), type(space))
                self.assertTrue(checks.equivalent(twin.sample(), copy.deepcopy(space).sample()))


class Environment(unittest.TestCase):
    def setUp(self):
        self.env = uavmarl.ParallelEnv(support.tiny_config())

    def test_it_is_a_pettingzoo_parallel_env_where_pettingzoo_is_importable(self):
        env = self.env
        self.assertIs(env.unwrapped, env)
        if MODE == "fallback":
            self.assertEqual(type(env).__mro__[1], object)
        else:
            self.assertIsInstance(env, _compat.pettingzoo.ParallelEnv)
            for agent in env.possible_agents:
                self.assertIsInstance(env.observation_space(agent), _compat.gymnasium.spaces.Box)
                self.assertIsInstance(env.action_space(agent), _compat.gymnasium.spaces.Discrete)
            self.assertIsInstance(env.state_space, _compat.gymnasium.spaces.Box)
        checks.check_spaces(self, env)

    def test_the_parallel_api(self):
        checks.check_parallel_api(self, self.env, resets=3)

    def test_seeded_environments_and_spaces_repeat_every_step(self):
        steps = checks.check_seed_determinism(
            self, lambda: uavmarl.ParallelEnv(support.tiny_config()))
        self.assertEqual(steps, 100)  # to the end of the episode, its infos compared

    def test_reset_with_a_seed_repeats_the_episode(self):
        env = self.env
        first = checks.play_to_the_end(env, 11, random_actions(0))
        again = checks.play_to_the_end(env, 11, random_actions(0))
        self.assertTrue(checks.equivalent(first, again))
        other = checks.play_to_the_end(env, 12, random_actions(0))
        self.assertFalse(checks.equivalent(first, other))

    def test_the_last_step_gives_all_five_dicts(self):
        checks.check_last_step(self, self.env, 3, random_actions(1))
        checks.check_last_step(self, self.env, 3, greedy_actions())
        # A mission that succeeds ends terminated, not truncated.
        env = uavmarl.ParallelEnv(support.tiny_config(mission__tasks_to_complete=1))
        checks.check_last_step(self, env, 3, greedy_actions())
        self.assertTrue(env.metrics()["success"])

    def test_observations_and_states_stay_inside_their_spaces(self):
        env = self.env
        checks.check_inside_spaces(self, env, range(20), random_actions(2))
        checks.check_inside_spaces(self, env, range(5), greedy_actions())
        brussels = uavmarl.ParallelEnv(None)  # 8 UAVs, 200 steps
        checks.check_inside_spaces(self, brussels, range(2), random_actions(3))
        checks.check_inside_spaces(self, brussels, range(2), greedy_actions())

    def test_the_bounds_hold_in_every_layout(self):
        # Short deadlines make late held tasks (the negative remaining times), offsets in
        # cells, more pending tasks and the optional blocks change the layout.
        variants = [dict(obs__offsets="steps", obs__pending_tasks=3),
                    dict(obs__mission_progress=True, obs__depot_flag=True),
                    dict(obs__mission_progress=True, mission__wind_down=False),
                    dict(tasks__deadline_critical=1, tasks__deadline_urgent=2,
                         tasks__deadline_standard=3, tasks__arrival_rate=0.5)]
        late = False
        for variant in variants:
            env = uavmarl.ParallelEnv(support.tiny_config(**variant))
            checks.check_spaces(self, env)
            checks.check_inside_spaces(self, env, range(5), random_actions(4))
            low, _ = checks.check_inside_spaces(self, env, range(5), greedy_actions())
            late = late or low[held_remaining_index(env)] < 0
        self.assertTrue(late, "no variant produced a late held task; the test lost its point")

    def test_infos_hold_no_nan(self):
        env = self.env
        undefined = set()
        for seed in range(10):
            _, steps = checks.play_to_the_end(env, seed, random_actions(seed))
            for result in steps:
                self.assertEqual(checks.nan_paths(result[4]), [])
            metrics = steps[-1][4]["uav_0"]["episode"]
            undefined |= {k for k, v in metrics.items() if v is None}
            if metrics["delivered"] == 0:
                self.assertIsNone(metrics["mean_latency_steps"])
            self.assertEqual(checks.nan_paths(env.metrics()), [])
        self.assertIn("mean_latency_steps", undefined)

    def test_the_global_state(self):
        env = self.env
        state = env.state()  # defined before the first reset too
        self.assertEqual(state.dtype, np.float32)
        self.assertEqual(state.shape, (5 * 2 + 10 * 10 + 1,))  # 5 N + 10 max_active + 1
        self.assertTrue(env.state_space.contains(state))
        env.reset(seed=1)
        for _ in range(30):
            env.step({a: 3 for a in env.agents})
        self.assertAlmostEqual(float(env.state()[-1]), 30 / 100)  # t / max_steps
        np.testing.assert_array_equal(env.state()[:10], env.state("uav_1")[:10])
        with self.assertRaisesRegex(ValueError, "unknown agent 'uav_9'"):
            env.state("uav_9")

    def test_str_names_the_environment(self):
        env = self.env
        self.assertIn("uavmarl_v0", str(env))
        self.assertIn("2 UAVs", str(env))
        self.assertIn("not reset", str(env))
        env.reset(seed=4)
        env.step({a: 0 for a in env.agents})
        self.assertIn("episode 0 of seed 4, step 1", str(env))
        self.assertIn("2 UAVs", str(uavmarl.VecEnv(3, support.tiny_config())))


class Copies(unittest.TestCase):
    def test_a_config_pickles_with_its_values_and_origins(self):
        config = support.tiny_config(fleet__size=3, tasks__arrival_rate=0.25)
        for twin in (pickle.loads(pickle.dumps(config)), copy.deepcopy(config), copy.copy(config)):
            self.assertEqual(twin, config)
            self.assertEqual(repr(twin), repr(config))
            self.assertEqual(twin.to_ini(), config.to_ini())
            for key in ("fleet.size", "tasks.arrival_rate", "scenario.file", "ppo.lr"):
                self.assertEqual(twin.origin(key), config.origin(key))
        self.assertEqual(pickle.loads(pickle.dumps(uavmarl.make_config())), uavmarl.make_config())

    def assert_same_future(self, env, twin, seed):
        """ENV and TWIN give the same steps from here to the episode's end, and the same
        episode after the next reset."""
        actions = random_actions(seed)
        while env.agents:
            chosen = actions(env)
            self.assertTrue(checks.equivalent(env.step(chosen), twin.step(chosen)))
        self.assertEqual(twin.agents, [])
        self.assertTrue(checks.equivalent(env.reset(), twin.reset()))
        self.assertEqual((env.episode, env.episode_seed), (twin.episode, twin.episode_seed))

    def test_a_copy_is_in_the_same_state(self):
        env = uavmarl.ParallelEnv(support.tiny_config())
        fresh = copy.deepcopy(env)
        self.assertEqual(fresh.agents, [])
        self.assertTrue(checks.equivalent(env.reset(), fresh.reset()))
        env.reset(seed=8)
        env.reset()  # episode 1
        for i, agent in enumerate(env.possible_agents):
            env.action_space(agent).seed(i)
            env.action_space(agent).sample()
        for _ in range(17):
            env.step({a: 1 for a in env.agents})
        for twin in (copy.deepcopy(env), pickle.loads(pickle.dumps(env))):
            self.assertEqual(str(twin), str(env))
            self.assertEqual(twin.agents, env.agents)
            self.assertTrue(checks.equivalent(twin.state_of_uavs(), env.state_of_uavs()))
            np.testing.assert_array_equal(twin.state(), env.state())
            self.assertEqual(twin.config, env.config)
            self.assertIsNot(twin.config, env.config)
            for agent in env.possible_agents:  # the spaces come with their generators
                self.assertEqual(twin.action_space(agent).sample(), copy.deepcopy(
                    env.action_space(agent)).sample())
        self.assert_same_future(env, copy.deepcopy(env), 5)
        ended = copy.deepcopy(env)
        self.assertEqual(ended.agents, env.agents)

    def test_a_pickle_plays_on_in_another_process(self):
        env = uavmarl.ParallelEnv(support.tiny_config())
        env.reset(seed=6)
        for _ in range(10):
            env.step({a: 2 for a in env.agents})
        code = ("import pickle, sys\n"
                "env = pickle.load(sys.stdin.buffer)\n"
                "out = [env.step({a: 3 for a in env.agents}) for _ in range(5)]\n"
                "pickle.dump(out, sys.stdout.buffer)\n")
        done = subprocess.run([sys.executable, "-c", code], input=pickle.dumps(env),
                              capture_output=True, env=os.environ.copy(), cwd=HERE)
        self.assertEqual(done.returncode, 0, done.stderr.decode())
        theirs = pickle.loads(done.stdout)
        mine = [env.step({a: 3 for a in env.agents}) for _ in range(5)]
        self.assertTrue(checks.equivalent(theirs, mine))


def run_child(extra_env, path_first=None):
    """This file run again in another mode; returns (exit code, output)."""
    env = dict(os.environ, UAVMARL_COMPAT_TEST_CHILD="1", **extra_env)
    if path_first:
        env["PYTHONPATH"] = os.pathsep.join([path_first, env.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, os.path.abspath(__file__)], env=env, cwd=HERE,
                          capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


class Modes(unittest.TestCase):
    @unittest.skipIf(CHILD, "run by the parent")
    def test_the_import_path_against_the_documented_protocol(self):
        if MODE == "packages":
            self.skipTest("the real packages are installed: RealPackages runs their tests")
        code, output = run_child({}, STANDINS)
        self.assertEqual(code, 0, output)
        self.assertIn("OK", output)

    @unittest.skipIf(CHILD, "run by the parent")
    def test_the_fallback_path_where_the_packages_are_installed(self):
        if MODE == "fallback":
            self.skipTest("this process is the fallback path")
        code, output = run_child({"UAVMARL_NO_GYMNASIUM": "1"})
        self.assertEqual(code, 0, output)

    def test_uavmarl_no_gymnasium_forces_the_fallback(self):
        env = dict(os.environ, UAVMARL_NO_GYMNASIUM="1",
                   PYTHONPATH=os.pathsep.join([STANDINS, os.environ.get("PYTHONPATH", "")]))
        code = ("import uavmarl, gymnasium\n"
                "env = uavmarl.ParallelEnv(None)\n"
                "print(uavmarl.compatibility(), type(env).__mro__[1].__name__,\n"
                "      isinstance(env.action_space('uav_0'), gymnasium.spaces.Space))\n")
        done = subprocess.run([sys.executable, "-c", code], env=env, cwd=HERE,
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(done.stdout.split(), ["{'gymnasium':", "None,", "'pettingzoo':", "None}",
                                               "object", "False"])

    def test_compatibility_names_what_the_module_builds_on(self):
        found = uavmarl.compatibility()
        self.assertEqual(set(found), {"gymnasium", "pettingzoo"})
        if MODE == "standins":
            self.assertEqual(found, {"gymnasium": "1.1.1+standin", "pettingzoo": "1.25.0+standin"})


@unittest.skipUnless(MODE == "packages" and _compat.pettingzoo is not None,
                     "gymnasium and pettingzoo are not installed (Debian 12 packages neither)")
class RealPackages(unittest.TestCase):
    """PettingZoo's own test utilities, where PettingZoo is installed."""

    def make(self):
        return uavmarl.ParallelEnv(support.tiny_config())

    def test_pettingzoos_parallel_tests(self):
        from pettingzoo.test import parallel_api_test, parallel_seed_test
        parallel_api_test(self.make(), num_cycles=1000)
        parallel_seed_test(self.make)

    def test_pettingzoos_aec_tests_through_parallel_to_aec(self):
        from pettingzoo.test import api_test, seed_test
        from pettingzoo.utils.conversions import parallel_to_aec
        api_test(parallel_to_aec(self.make()), num_cycles=1000)
        seed_test(lambda: parallel_to_aec(self.make()))

    def test_pettingzoos_state_tests(self):
        from pettingzoo.test.state_test import state_test
        from pettingzoo.utils.conversions import parallel_to_aec
        state_test(parallel_to_aec(self.make()), self.make(), num_cycles=200)

    def test_gymnasium_builds_composite_spaces_of_them(self):
        # What RLlib's PettingZoo wrapper does with the per-agent spaces.
        env = self.make()
        spaces = _compat.gymnasium.spaces
        joint = spaces.Dict({a: env.observation_space(a) for a in env.possible_agents})
        joint.seed(0)
        self.assertTrue(joint.contains(joint.sample()))
        self.assertEqual(spaces.flatdim(env.observation_space("uav_0")), env.observation_size)


if __name__ == "__main__":
    unittest.main()
