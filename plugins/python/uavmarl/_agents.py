"""What ParallelEnv and VecEnv share: agent names and spaces."""

import math
import numbers

import numpy as np

from .spaces import Box, Discrete

ACTION_COUNT = 5  # 0 stay, 1 north, 2 south, 3 east, 4 west (core/env/RULES.md section 2)


def agent_names(fleet_size):
    return [f"uav_{i}" for i in range(fleet_size)]


def observation_box(batch):
    """The observation space: every float's true bounds, from the layout and the
    configuration (core/env/observation_bounds.h)."""
    low, high = batch.observation_bounds
    return Box(low, high, (batch.observation_size,), np.float32)


def state_box(batch):
    """The global state's space (core/env/global_state.h), bounded likewise."""
    low, high = batch.global_state_bounds
    return Box(low, high, (batch.global_state_size,), np.float32)


def action_discrete():
    return Discrete(ACTION_COUNT)


def agent_index(name, possible_agents):
    try:
        return possible_agents.index(name)
    except ValueError:
        raise ValueError(f"unknown agent {name!r}; agents are uav_0 to "
                         f"uav_{len(possible_agents) - 1}") from None


def whole_number(name, value, minimum):
    """VALUE as an int, or ValueError naming NAME and what is allowed."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < minimum:
        raise ValueError(f"{name}: {value!r}; allowed: integer >= {minimum}")
    return int(value)


def without_nan(metrics):
    """METRICS with None for NaN (a rate of a class that had no task, the latency of an
    episode that delivered nothing), so that equal episodes give equal dicts (NaN != NaN)."""
    return {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in metrics.items()}
