"""A stand-in for gymnasium (see ../README.md): only gymnasium.spaces' base classes."""
STANDIN = True
__version__ = "1.1.1+standin"

from . import spaces  # noqa: E402,F401  (import gymnasium makes gymnasium.spaces)
