"""What ParallelEnv and VecEnv share: agent names and spaces."""

import numbers

import numpy as np

from .spaces import Box, Discrete

ACTION_COUNT = 5  # 0 stay, 1 north, 2 south, 3 east, 4 west (core/env/RULES.md section 2)


def agent_names(fleet_size):
    return [f"uav_{i}" for i in range(fleet_size)]


def observation_box(observation_size):
    # Offsets are bounded by the grid, but a late task's remaining time is not, so the box
    # does not claim finite bounds it cannot keep.
    return Box(-np.inf, np.inf, (observation_size,), np.float32)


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
