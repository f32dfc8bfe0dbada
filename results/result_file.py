"""What the scripts of results/ share: opening uavmarl result files, reading their stored
configuration, and refusing bad input the same way (a message that names the file and what
is wrong, exit code 2, nothing written), as the `uavmarl` command does (cli/README.md).
The layout they read is in results/README.md.
"""

import configparser
import sys

import h5py

EXIT_USAGE = 2


class UsageError(Exception):
    """Bad input: the message says what and which file; exit code 2."""


def open_result(path):
    """The file PATH opened read-only as HDF5 (use it in a `with`), or a UsageError."""
    if not path.is_file():
        raise UsageError(f"{path}: no such file")
    try:
        return h5py.File(path, "r")
    except OSError as error:
        raise UsageError(f"{path}: unreadable as HDF5 ({error})") from error


def root_attr(file, name):
    if name not in file.attrs:
        raise KeyError(f"no root attribute '{name}' (not a uavmarl result file?)")
    return str(file.attrs[name])


def read_config(file):
    """The run's whole configuration, the root attribute `config` (INI text), parsed."""
    config = configparser.ConfigParser(interpolation=None, strict=False)
    config.read_string(root_attr(file, "config"))
    return config


def config_value(config, section, key, parse):
    if not config.has_option(section, key):
        raise KeyError(f"its configuration has no {section}.{key}")
    return parse(config.get(section, key))


def exit_code_of(program, run, *arguments):
    """Runs RUN(*ARGUMENTS); a UsageError becomes `PROGRAM: message` on stderr and exit 2."""
    try:
        run(*arguments)
    except UsageError as error:
        print(f"{program}: {error}", file=sys.stderr)
        return EXIT_USAGE
    return 0
