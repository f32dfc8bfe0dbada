"""uavmarl for Python: the medical-delivery simulator, its configuration and its policies.

    import uavmarl
    config = uavmarl.make_config(overrides={"fleet.size": 8})
    env = uavmarl.ParallelEnv(config)            # PettingZoo-style, dicts keyed uav_0 ...
    envs = uavmarl.VecEnv(64, config, seed=0)     # EnvPool-style, numpy arrays written in place
    policy = uavmarl.Policy.load("results/quick/ppo-n8-l0.2-s0.h5")

Built by the project's CMake into build/python/uavmarl/; import it with
PYTHONPATH=build/python /usr/bin/python3. plugins/python/README.md describes the API, the
seed rule shared with `uavmarl eval` and the auto-reset semantics.
"""

import os as _os

from . import _uavmarl

__version__ = _uavmarl.__version__


def _load_default_plugins():
    # The default plug-ins (random, greedy): in the build tree they live in <build>/plugins,
    # two folders above this package (build/python/uavmarl); installed, in
    # <prefix>/lib/uavmarl/plugins, three above it (<prefix>/lib/python3/dist-packages/uavmarl).
    here = _os.path.dirname(_os.path.abspath(__file__))
    for relative in (("..", "..", "plugins"), ("..", "..", "..", "uavmarl", "plugins")):
        directory = _os.path.normpath(_os.path.join(here, *relative))
        if _os.path.isdir(directory):
            _uavmarl.load_plugin_directory(directory)
            return


_load_default_plugins()

from ._compat import compatibility  # noqa: E402
from .config import Config, make_config  # noqa: E402
from .spaces import Box, Discrete  # noqa: E402
from .parallel_env import ParallelEnv  # noqa: E402
from .vec_env import VecEnv  # noqa: E402
from .policy import Policy  # noqa: E402

episode_seed = _uavmarl.episode_seed
load_plugin = _uavmarl.load_plugin


def policy_names():
    """The registered heuristic policies (`uavmarl list`), e.g. ['greedy', 'random']."""
    return [name for name in _uavmarl.policy_names().split(", ") if name]


def algorithm_names():
    """The registered learning algorithms whose checkpoints Policy.load reads."""
    return [name for name in _uavmarl.algorithm_names().split(", ") if name]


__all__ = [
    "Box", "Config", "Discrete", "ParallelEnv", "Policy", "VecEnv", "algorithm_names",
    "compatibility", "episode_seed", "load_plugin", "make_config", "policy_names",
]
