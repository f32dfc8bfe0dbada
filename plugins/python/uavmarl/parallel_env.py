"""ParallelEnv: one episode at a time in PettingZoo's parallel API, per-agent dicts keyed
uav_0 ... The j-th reset after reset(seed=S) plays episode j of `uavmarl eval --seed S`."""

import numpy as np

from . import _uavmarl
from ._agents import (ACTION_COUNT, action_discrete, agent_index, agent_names, observation_box,
                      state_box, whole_number, without_nan)
from ._compat import parallel_env_base
from .config import resolve_config

# What __getstate__ leaves out: the C++ batch and the views into it, rebuilt on unpickling.
_NATIVE = ("_batch", "_observations", "_rewards", "_terminated", "_truncated", "_actions")


class ParallelEnv(parallel_env_base()):
    """The medical-delivery environment of core/env/RULES.md in PettingZoo's parallel API;
    a pettingzoo.ParallelEnv when pettingzoo is importable.

    reset(seed=None, options=None) -> (observations, infos)
    step(actions) -> (observations, rewards, terminations, truncations, infos)
    state() -> the global state, in state_space

    Every UAV acts in every step until the episode ends, when all agents leave at once
    (`agents` becomes empty) and each agent's info holds "episode": the episode's metrics,
    named as the /eval/episodes columns of a result file, None where a rate is undefined
    (no NaN). Observations are float32 arrays of observation_size values (copies, safe to
    keep), always inside observation_space(agent). Pickling and copy.deepcopy give an
    environment in the same state: same seed, episode and step (the episode's actions are
    replayed), spaces with their generators.
    """

    metadata = {"name": "uavmarl_v0", "render_modes": [], "is_parallelizable": True}
    render_mode = None

    def __init__(self, config=None):
        self.config = resolve_config(config)
        self._attach(self.config["run.seed"])
        self.possible_agents = agent_names(self._batch.fleet_size)
        self.agents = []
        self.observation_spaces = {a: observation_box(self._batch) for a in self.possible_agents}
        self.action_spaces = {a: action_discrete() for a in self.possible_agents}
        self.state_space = state_box(self._batch)
        self._seed = self._batch.seed
        self._next_episode = 0
        self._episode_actions = []  # this episode's actions (bytes), replayed by a copy
        self._started = False

    def _attach(self, seed):
        self._batch = _uavmarl.BatchEnv(self.config, 1, seed, 1, False)
        self._observations = self._batch.observations_view()[0]
        self._rewards = self._batch.rewards_view()[0]
        self._terminated = self._batch.terminated_view()
        self._truncated = self._batch.truncated_view()
        self._actions = np.zeros(self._batch.fleet_size, dtype=np.int8)

    def __getstate__(self):
        state = {k: v for k, v in self.__dict__.items() if k not in _NATIVE}
        state["_episode_index"] = self.episode
        return state

    def __setstate__(self, state):
        episode = state.pop("_episode_index")
        self.__dict__.update(state)
        self._attach(self._seed)
        if self._started:
            self._batch.reset_env(0, episode)
            for actions in self._episode_actions:
                self._actions[:] = np.frombuffer(actions, dtype=np.int8)
                self._batch.step(self._actions)

    @property
    def unwrapped(self):
        return self

    def __str__(self):
        where = (f"episode {self.episode} of seed {self._seed}, step "
                 f"{len(self._episode_actions)}" if self._started else "not reset")
        return (f"{self.metadata['name']}: {self.max_num_agents} UAVs, observations of "
                f"{self.observation_size} floats, 5 actions, {where}")

    @property
    def observation_size(self):
        return self._batch.observation_size

    @property
    def observation_layout(self):
        """The observation's blocks and their offsets (core/env/RULES.md section 7)."""
        return self._batch.observation_layout

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    @property
    def episode(self):
        """The `uavmarl eval` episode index being played."""
        return int(self._batch.episodes_view()[0])

    @property
    def episode_seed(self):
        return int(self._batch.episode_seeds_view()[0])

    def observation_space(self, agent):
        agent_index(agent, self.possible_agents)  # an unknown name raises, naming the agents
        return self.observation_spaces[agent]

    def action_space(self, agent):
        agent_index(agent, self.possible_agents)
        return self.action_spaces[agent]

    def reset(self, seed=None, options=None):
        """Starts an episode. seed=S: episode 0 of `uavmarl eval --seed S`, and the resets
        after it episodes 1, 2, ...; options={"episode": e}: episode e of the current seed."""
        episode = self._next_episode
        if seed is not None:
            self._seed = whole_number("seed", seed, 0)
            self._batch.reset(self._seed)
            episode = 0
        if options and "episode" in options:
            episode = whole_number("options['episode']", options["episode"], 0)
        self._batch.reset_env(0, episode)
        self._next_episode = episode + 1
        self._episode_actions = []
        self._started = True
        self.agents = list(self.possible_agents)
        return self._observation_dict(), {a: {} for a in self.agents}

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("the episode has ended (or never started); call reset() first")
        self._load_actions(actions)
        self._batch.step(self._actions)
        self._episode_actions.append(self._actions.tobytes())
        observations = self._observation_dict()
        rewards = {a: float(self._rewards[i]) for i, a in enumerate(self.agents)}
        terminated, truncated = bool(self._terminated[0]), bool(self._truncated[0])
        terminations = {a: terminated for a in self.agents}
        truncations = {a: truncated for a in self.agents}
        infos = {a: {} for a in self.agents}
        if terminated or truncated:
            metrics = without_nan(self._batch.finished_metrics(0))
            infos = {a: {"episode": metrics} for a in self.agents}
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def state(self, agent=None):
        """The global state a centralised critic reads (core/env/global_state.h): every
        UAV's position, payload, task flag and battery, every active task (offsets relative
        to AGENT, uav_0 by default), t / max_steps; float32, inside state_space."""
        uav = 0 if agent is None else agent_index(agent, self.possible_agents)
        return self._batch.global_state(0, uav)

    def state_of_uavs(self):
        """The world between steps: step, positions [N, 2] (cell x, y), payload, battery_wh,
        task_id (-1 none), grounded, clinic inventory and the number of active tasks."""
        return self._batch.state(0)

    def metrics(self):
        """The current episode's metrics so far (None where a rate is undefined)."""
        return without_nan(self._batch.metrics(0))

    def render(self):
        return None

    def close(self):
        pass

    def _observation_dict(self):
        return {a: self._observations[i].copy() for i, a in enumerate(self.possible_agents)}

    def _load_actions(self, actions):
        if not hasattr(actions, "items"):
            raise TypeError(f"actions: expected a dict agent -> action, got {type(actions).__name__}")
        given = set()
        for agent, action in actions.items():
            i = agent_index(agent, self.possible_agents)
            try:
                value = int(action)
            except (TypeError, ValueError):
                raise ValueError(f"actions[{agent!r}] = {action!r} is not an action; allowed: "
                                 "0 stay, 1 north, 2 south, 3 east, 4 west") from None
            if value != action or not 0 <= value < ACTION_COUNT:
                raise ValueError(f"actions[{agent!r}] = {action!r} is not an action; allowed: "
                                 "0 stay, 1 north, 2 south, 3 east, 4 west")
            self._actions[i] = value
            given.add(agent)
        missing = [a for a in self.agents if a not in given]
        if missing:
            raise ValueError(f"actions: no action for {', '.join(missing)}; every agent acts "
                             "in every step")
