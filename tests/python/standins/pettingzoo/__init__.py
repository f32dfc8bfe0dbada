"""A stand-in for pettingzoo (see ../README.md): only ParallelEnv, the base class of
PettingZoo 1.25's parallel API, with its documented defaults."""
STANDIN = True
__version__ = "1.25.0+standin"


class ParallelEnv:
    metadata = {}

    def reset(self, seed=None, options=None):
        raise NotImplementedError

    def step(self, actions):
        raise NotImplementedError

    def render(self):
        raise NotImplementedError

    def close(self):
        pass

    def state(self):
        raise NotImplementedError("state() is not implemented")

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def __str__(self):
        return self.metadata.get("name", type(self).__name__)

    @property
    def unwrapped(self):
        return self
