"""Policy: a trained checkpoint, loaded as `uavmarl eval --checkpoint` loads it, or a
registered heuristic (greedy, random), acting on observations or on an environment."""

import os

from . import _uavmarl
from ._agents import whole_number
from .config import resolve_config
from .parallel_env import ParallelEnv
from .vec_env import VecEnv


class Policy:
    """act(observations [N, D] or [E, N, D]) -> int8 actions [N] or [E, N]: learned policies.
    act_env(env) -> actions for a ParallelEnv (a dict) or a VecEnv (an [E, N] array): every
    policy, heuristics included, since they read the environment's state. On a VecEnv of
    seed S, act_env with deterministic=False plays the same episodes as
    `uavmarl eval --seed S --stochastic`: each row starts every episode with its seed."""

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, path, config=None):
        """The policy trained into PATH (a `uavmarl train` result or checkpoint file). CONFIG
        (a Config or a dict of overrides) is the environment it will act in; by default the
        one the file was trained on. Raises ValueError as `uavmarl eval --checkpoint` would."""
        path = os.fspath(path)
        if config is None:
            config = _uavmarl._stored_config(path)
        return cls(_uavmarl.Policy.from_checkpoint(path, resolve_config(config)))

    @classmethod
    def heuristic(cls, name):
        """A registered heuristic (uavmarl.policy_names()), acting through act_env."""
        return cls(_uavmarl.Policy.heuristic(name))

    name = property(lambda self: self._core.name)
    reads_state = property(lambda self: self._core.reads_state,
                           doc="True for heuristics, which act only through act_env")
    fleet_size = property(lambda self: self._core.fleet_size)
    observation_size = property(lambda self: self._core.observation_size)

    def act(self, observations, deterministic=True, out=None):
        """Most likely actions (or sampled ones) for observations [N, D] or [E, N, D]; row e
        keeps its own state (a recurrent policy's) until reset()."""
        return self._core.act(observations, deterministic, out)

    def act_env(self, env, deterministic=True, out=None):
        """Actions for the current step of ENV, a ParallelEnv (returns {agent: action}) or a
        VecEnv (returns int8 [E, N], into OUT when given)."""
        if isinstance(env, VecEnv):
            return self._core.act_env(env._core, not deterministic, out, False)
        if isinstance(env, ParallelEnv):
            actions = self._core.act_env(env._batch, not deterministic, out, True)
            return {a: int(actions[i]) for i, a in enumerate(env.possible_agents)}
        raise TypeError(f"env: expected a uavmarl.ParallelEnv or uavmarl.VecEnv, got "
                        f"{type(env).__name__}")

    def reset(self, seed=0):
        """Forgets every row's state; act() rows then start anew, seeded from SEED."""
        self._core.reset(whole_number("seed", seed, 0))

