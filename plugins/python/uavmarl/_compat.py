"""Which of gymnasium and pettingzoo the module builds on, decided once at import.

When `gymnasium` is importable, uavmarl.Box and uavmarl.Discrete subclass
gymnasium.spaces.Box and Discrete; when `pettingzoo` is importable, uavmarl.ParallelEnv
subclasses pettingzoo.ParallelEnv. Otherwise (Debian 12 packages neither) the module uses
its own spaces, which follow gymnasium's protocol, and a plain base class. The environment
variable UAVMARL_NO_GYMNASIUM=1 takes the second path even where the packages are
installed, so that both paths can be tested on one machine. Written for PettingZoo 1.25
and Gymnasium 1.1 (plugins/python/README.md)."""

import os

WRITTEN_FOR = {"gymnasium": "1.1", "pettingzoo": "1.25"}


def _disabled():
    return os.environ.get("UAVMARL_NO_GYMNASIUM", "") not in ("", "0")


def _import_gymnasium():
    if _disabled():
        return None
    try:
        import gymnasium
        import gymnasium.spaces  # noqa: F401
    except ImportError:
        return None
    return gymnasium


def _import_pettingzoo():
    if _disabled() or gymnasium is None:
        return None
    try:
        import pettingzoo
    except ImportError:
        return None
    return pettingzoo


gymnasium = _import_gymnasium()
pettingzoo = _import_pettingzoo()


def parallel_env_base():
    """pettingzoo.ParallelEnv, or object without pettingzoo."""
    return pettingzoo.ParallelEnv if pettingzoo is not None else object


def compatibility():
    """{"gymnasium": version or None, "pettingzoo": version or None}: the packages the
    module subclasses (None: not importable, or UAVMARL_NO_GYMNASIUM is set)."""
    return {name: getattr(module, "__version__", "unknown") if module is not None else None
            for name, module in (("gymnasium", gymnasium), ("pettingzoo", pettingzoo))}
