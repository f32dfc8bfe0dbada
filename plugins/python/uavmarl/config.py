"""make_config: the CLI's keys, presets and INI files, layered as the CLI layers them."""

import numbers
import os

from . import _uavmarl

Config = _uavmarl.Config


def _value_text(key, value):
    """A Python value as the text the CLI would be given for KEY."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))  # the shortest text that reads back to the same double
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    if isinstance(value, (list, tuple)):  # list keys such as ppo.hidden = 64,64
        return ",".join(_value_text(key, item) for item in value)
    raise TypeError(f"overrides[{key!r}]: {type(value).__name__} value {value!r}; expected "
                    "bool, int, float, str or a list of them")


def _as_list(value, what):
    if value is None:
        return []
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    try:
        return [os.fspath(item) for item in value]
    except TypeError:
        raise TypeError(f"{what}: expected a path or a list of paths, got {value!r}") from None


def make_config(ini=None, overrides=None, preset=None):
    """A Config, as `uavmarl eval --preset P --config INI ... --key value` would resolve it.

    ini: an INI file or a list of them (later files win); overrides: {key: value}, with the
    CLI's full names ("fleet.size") or short aliases ("fleet"); preset: a built-in preset
    name or a list of them ("paper-table", "rllib-defaults"). Precedence: defaults < presets
    < INI files < overrides. Raises ValueError with the CLI's message for an unknown key,
    a bad value, a malformed INI file (naming file and line) or a scenario that does not
    load.
    """
    if overrides is None:
        overrides = {}
    if not hasattr(overrides, "items"):
        raise TypeError(f"overrides: expected a dict of key -> value, got {overrides!r}")
    pairs = [(str(key), _value_text(key, value)) for key, value in overrides.items()]
    return _uavmarl._make_config(_as_list(preset, "preset"), _as_list(ini, "ini"), pairs)


def resolve_config(config):
    """A Config from a Config, a dict of overrides, or None (every key at its default)."""
    if config is None:
        return make_config()
    if isinstance(config, Config):
        return config
    if hasattr(config, "items"):
        return make_config(overrides=config)
    raise TypeError(f"config: expected a uavmarl.Config (see make_config), a dict of "
                    f"overrides or None, got {type(config).__name__}")
