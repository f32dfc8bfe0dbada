"""VecEnv: E environments stepped together in the EnvPool style, numpy arrays owned by the
C++ side and rewritten in place by every step (no copy, no allocation per step)."""

import numpy as np

from . import _uavmarl
from ._agents import action_discrete, agent_names, observation_box, whole_number, without_nan
from ._compat import gymnasium
from .config import resolve_config


def _same_step_autoreset():
    """gymnasium.vector.AutoresetMode.SAME_STEP (Gymnasium >= 1.1), or its value."""
    mode = getattr(getattr(gymnasium, "vector", None), "AutoresetMode", None)
    return mode.SAME_STEP if mode is not None else "SameStep"


class VecEnv:
    """E environments of N UAVs each, stepped together.

    Arrays (views of C++ buffers, read-only, the same objects every step):
      observations [E, N, D] float32, rewards [E, N] float32, terminated [E] bool,
      truncated [E] bool, final_observations [E, N, D] float32, episodes [E] uint64
      (the `uavmarl eval` episode each environment is playing), episode_seeds [E] uint64.
    step(actions) takes an integer array [E, N] (int8 native; int64 and other integer
    types are copied in), steps every environment without the GIL, and returns the tuple
    (observations, rewards, terminated, truncated), the same tuple object every time.

    Auto-reset: an environment whose episode ends in a step reports terminated or
    truncated and that step's rewards; its last observation goes to final_observations
    (bootstrap a time-out from it) and observations already holds the first one of its next
    episode. episode_metrics(k) then returns the finished episode's metrics.

    Seeds: with seed S, environment k plays the episodes k, k + E, k + 2E, ... of
    `uavmarl eval --seed S`, seeded uavmarl.episode_seed(S, episode), whatever `threads`.
    """

    metadata = {"name": "uavmarl_v0", "render_modes": [], "autoreset_mode": _same_step_autoreset()}
    render_mode = None

    def __init__(self, num_envs, config=None, seed=None, threads=1):
        self.config = resolve_config(config)
        if seed is None:
            seed = self.config["run.seed"]
        num_envs = whole_number("num_envs", num_envs, 1)
        seed = whole_number("seed", seed, 0)
        threads = whole_number("threads", threads, 0)
        self._core = _uavmarl.BatchEnv(self.config, num_envs, seed, threads, True)
        core = self._core
        self.observations = core.observations_view()
        self.rewards = core.rewards_view()
        self.terminated = core.terminated_view()
        self.truncated = core.truncated_view()
        self.final_observations = core.final_observations_view()
        self.episodes = core.episodes_view()
        self.episode_seeds = core.episode_seeds_view()
        self._result = (self.observations, self.rewards, self.terminated, self.truncated)
        self._step = core.step
        self.possible_agents = agent_names(core.fleet_size)
        self.agents = self.possible_agents
        self.single_observation_space = observation_box(core)
        self.single_action_space = action_discrete()

    num_envs = property(lambda self: self._core.num_envs)
    num_agents = property(lambda self: self._core.fleet_size, doc="UAVs per environment, N")
    observation_size = property(lambda self: self._core.observation_size)
    threads = property(lambda self: self._core.threads)
    seed = property(lambda self: self._core.seed)
    observation_layout = property(lambda self: self._core.observation_layout)

    @property
    def unwrapped(self):
        return self

    def __str__(self):
        return (f"uavmarl.VecEnv: {self.num_envs} environments of {self.num_agents} UAVs, "
                f"seed {self.seed}, {self.threads} thread(s)")

    def observation_space(self, agent=None):
        return self.single_observation_space

    def action_space(self, agent=None):
        return self.single_action_space

    def reset(self, seed=None):
        """Every environment starts over: environment k plays episode k of `uavmarl eval
        --seed S` (S = seed, or the current seed). Returns observations."""
        self._core.reset(self._core.seed if seed is None else whole_number("seed", seed, 0))
        return self.observations

    def step(self, actions):
        self._step(actions)
        return self._result

    def done_envs(self):
        """The environments whose episode ended in the last step."""
        return np.flatnonzero(self.terminated | self.truncated)

    def episode_metrics(self, k):
        """The metrics of the episode environment k ended in the last step (valid when it
        did), named as the /eval/episodes columns, with its "episode" index and "seed";
        None where a rate is undefined (NaN in the /eval/episodes row)."""
        return without_nan(self._core.finished_metrics(int(k)))

    def metrics(self, k):
        """Environment k's current episode's metrics so far (None where undefined)."""
        return without_nan(self._core.metrics(int(k)))

    def state_of_uavs(self, k):
        """Environment k's world between steps (see ParallelEnv.state_of_uavs)."""
        return self._core.state(int(k))

    def close(self):
        pass
