"""What PettingZoo's own test utilities (pettingzoo.test: parallel_api_test,
parallel_seed_test, the AEC api_test and state test, PettingZoo 1.25) ask of a parallel
environment, written as checks of our own so that they run without PettingZoo: the same
properties, in our words, with unittest assertions. test_compat.py runs them on
uavmarl.ParallelEnv in both of the module's modes (with gymnasium/pettingzoo, and without)."""

import math
import numbers

import numpy as np


def equivalent(a, b):
    """Exactly the same data: same types, dict keys, array shapes, dtypes and values, and
    equal scalars. NaN is not equal to NaN here, as in gymnasium's data_equivalence, which
    is why infos must hold no NaN."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(equivalent(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(equivalent(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.all(a == b))
    return bool(a == b)


def nan_paths(value, path="infos"):
    """Where VALUE (a nest of dicts and lists) holds a float NaN."""
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in nan_paths(v, f"{path}[{k!r}]")]
    if isinstance(value, (list, tuple)):
        return [p for i, v in enumerate(value) for p in nan_paths(v, f"{path}[{i}]")]
    if isinstance(value, (float, np.floating)) and math.isnan(value):
        return [path]
    if isinstance(value, np.ndarray) and value.dtype.kind == "f" and np.isnan(value).any():
        return [path]
    return []


def check_spaces(test, env):
    """Every agent's spaces: the very same objects at every call (seeding a space must
    stick), a bounded float Box of the observation's shape, and a Discrete action space."""
    for agent in env.possible_agents:
        test.assertIs(env.observation_space(agent), env.observation_space(agent))
        test.assertIs(env.action_space(agent), env.action_space(agent))
        box = env.observation_space(agent)
        test.assertEqual(box.shape, (env.observation_size,))
        test.assertEqual(box.dtype, np.float32)
        test.assertEqual(box.low.shape, box.shape)
        test.assertEqual(box.high.shape, box.shape)
        test.assertTrue(np.all(np.isfinite(box.low)) and np.all(np.isfinite(box.high)))
        test.assertTrue(np.all(box.low <= box.high))
        test.assertFalse(np.all(box.low == box.high))
    test.assertEqual(env.state_space.shape, env.state().shape)
    test.assertTrue(np.all(np.isfinite(env.state_space.low)))
    test.assertTrue(np.all(np.isfinite(env.state_space.high)))


def check_parallel_api(test, env, cycles=300, resets=2):
    """The parallel API over RESETS episodes of random actions drawn from the spaces."""
    test.assertIs(env.unwrapped, env)
    env.reset(seed=0, options={"some option": 1})  # reset takes seed and options
    for _ in range(resets):
        observations, infos = env.reset()
        test.assertIsInstance(observations, dict)
        test.assertIsInstance(infos, dict)
        test.assertTrue(set(env.agents) <= set(observations))
        test.assertTrue(set(env.agents) <= set(infos))
        test.assertEqual(env.num_agents, len(env.agents))
        test.assertEqual(env.max_num_agents, len(env.possible_agents))
        live, finished = set(env.agents), set()
        for _ in range(cycles):
            actions = {a: env.action_space(a).sample() for a in env.agents}
            result = env.step(actions)
            test.assertEqual(len(result), 5)
            for name, d in zip(("observations", "rewards", "terminations", "truncations",
                                "infos"), result):
                test.assertIsInstance(d, dict, name)
                # every agent that acted gets a value, no agent that had left does
                test.assertEqual(set(d), live, name)
            observations, rewards, terminations, truncations, infos = result
            for agent in live:
                test.assertTrue(env.observation_space(agent).contains(observations[agent]))
                test.assertIsInstance(rewards[agent], numbers.Real)
                test.assertIsInstance(terminations[agent], bool)
                test.assertIsInstance(truncations[agent], bool)
                test.assertIsInstance(infos[agent], dict)
            test.assertTrue(set(env.agents) <= set(env.possible_agents))
            test.assertFalse(set(env.agents) & finished, "an agent came back after it ended")
            ended = {a for a in live if terminations[a] or truncations[a]}
            finished |= ended
            live -= ended
            test.assertEqual(set(env.agents), live)
            test.assertEqual(env.num_agents, len(env.agents))
            if not live:
                test.assertEqual(finished, set(env.possible_agents))
                break


def seed_spaces(env):
    for i, agent in enumerate(env.agents):
        env.action_space(agent).seed(42 + i)
        env.observation_space(agent).seed(42 + i)


def check_seed_determinism(test, make_env, cycles=500):
    """Two environments reset with one seed, their action spaces seeded alike, sampling
    from the spaces' own generators: the same actions, and the same five dicts at every
    step, the last one (metrics in the infos) included."""
    first, second = make_env(), make_env()
    for env in (first, second):
        env.reset(seed=42)
        seed_spaces(env)
    steps = 0
    while first.agents and steps < cycles:
        actions = {a: first.action_space(a).sample() for a in first.agents}
        again = {a: second.action_space(a).sample() for a in second.agents}
        test.assertTrue(equivalent(actions, again), "the seeded spaces sampled differently")
        a, b = first.step(actions), second.step(again)
        for name, x, y in zip(("observations", "rewards", "terminations", "truncations",
                               "infos"), a, b):
            test.assertTrue(equivalent(x, y), f"{name} differ at step {steps}")
        steps += 1
    test.assertEqual(first.agents, second.agents)
    return steps


def play_to_the_end(env, seed, actions_for):
    """Steps from reset(seed) until the episode ends; returns every step's results and the
    observations of the reset."""
    observations, _ = env.reset(seed=seed)
    steps = []
    while env.agents:
        steps.append(env.step(actions_for(env)))
    return observations, steps


def check_last_step(test, env, seed, actions_for):
    """The step that ends the episode gives all five dicts, keyed by every agent, each agent
    terminated or truncated with its metrics in "episode", and leaves no agent."""
    _, steps = play_to_the_end(env, seed, actions_for)
    observations, rewards, terminations, truncations, infos = steps[-1]
    for d in steps[-1]:
        test.assertEqual(set(d), set(env.possible_agents))
    for agent in env.possible_agents:
        test.assertTrue(terminations[agent] or truncations[agent])
        test.assertIn("episode", infos[agent])
        test.assertTrue(env.observation_space(agent).contains(observations[agent]))
    test.assertEqual(env.agents, [])
    test.assertEqual(nan_paths(infos), [])


def observations_outside(env, observations):
    """The agents whose observation leaves its space, with the offending floats."""
    out = {}
    for agent, value in observations.items():
        box = env.observation_space(agent)
        if not box.contains(value):
            bad = np.flatnonzero((value < box.low) | (value > box.high))
            out[agent] = [(int(i), float(value[i]), float(box.low[i]), float(box.high[i]))
                          for i in bad]
    return out


def check_inside_spaces(test, env, seeds, actions_for):
    """Every observation of every step (resets included) and every state lies inside its
    space. Returns the lowest and highest observed floats, per position."""
    low = np.full(env.observation_size, np.inf, dtype=np.float32)
    high = np.full(env.observation_size, -np.inf, dtype=np.float32)
    for seed in seeds:
        observations, _ = env.reset(seed=seed)
        while True:
            test.assertEqual(observations_outside(env, observations), {}, f"seed {seed}")
            test.assertTrue(env.state_space.contains(env.state()), f"seed {seed}")
            stacked = np.stack(list(observations.values()))
            low, high = np.minimum(low, stacked.min(0)), np.maximum(high, stacked.max(0))
            if not env.agents:
                break
            observations = env.step(actions_for(env))[0]
    return low, high
