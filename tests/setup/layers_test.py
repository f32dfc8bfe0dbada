#!/usr/bin/env python3
"""The core's layers (core/CMakeLists.txt) hold, and README.md lists them as they are.

core/CMakeLists.txt builds one library per layer, each seeing only its own headers and
those of the layers below it. This test checks, from outside the build:

1. every `#include "core/..."` under core/ names the file's own layer or one below it (a
   clear list of offenders, where the compiler would stop at the first), and no source
   includes by a relative path (`#include "../x.h"`), which would slip past the trees;
2. the build really enforces it: a file compiled with a layer's flags (from
   compile_commands.json) cannot include a header of a layer above, and can include one of
   each layer below;
3. the Python module links no library of the service, the OpenStreetMap reader or bench;
4. README.md's "Layout" section lists the layers in order, each with its paths and the
   layers it builds on, exactly as core/CMakeLists.txt declares them.

Usage: layers_test.py --source SRC --build BUILD [--readelf PATH]
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def parse_layers(cmake_text):
    """[(name, paths, lower)] in declaration order, from uavmarl_add_layer(...) calls."""
    layers = []
    for call in re.finditer(r"^uavmarl_add_layer\((.*?)\)\s*$", cmake_text, re.M | re.S):
        words = call.group(1).split()
        name, section, fields = words[0], None, {"PATHS": [], "LAYERS": []}
        for word in words[1:]:
            if word in ("PATHS", "LAYERS", "PUBLIC", "PRIVATE", "SOURCES"):
                section = word
            elif section in fields:
                fields[section].append(word)
        layers.append((name, fields["PATHS"], fields["LAYERS"]))
    return layers


def visible_layers(layers):
    """For each layer, itself and every layer it reaches through LAYERS."""
    lower = {name: set(below) for name, _, below in layers}
    result = {}
    for name, _, _ in layers:
        seen, stack = {name}, [name]
        while stack:
            for below in lower[stack.pop()]:
                if below not in seen:
                    seen.add(below)
                    stack.append(below)
        result[name] = seen
    return result


def layer_of(path, layers):
    for name, paths, _ in layers:
        for owned in paths:
            if path == owned or path.startswith(owned + "/"):
                return name
    return None


def check_includes(source, layers, visible):
    problems = []
    for folder in ("core", "algorithms", "cli", "plugins"):
        for root, _, files in os.walk(os.path.join(source, folder)):
            for file in files:
                if not file.endswith((".h", ".cpp", ".cc")):
                    continue
                path = os.path.relpath(os.path.join(root, file), source)
                text = open(os.path.join(source, path), encoding="utf-8").read()
                own = layer_of(path, layers)
                for match in INCLUDE.finditer(text):
                    line = text.count("\n", 0, match.start()) + 1
                    target = match.group(1)
                    if target.startswith(".") or "/../" in target:
                        problems.append(f"{path}:{line}: relative include \"{target}\"")
                        continue
                    if own is None or not target.startswith("core/"):
                        continue
                    theirs = layer_of(target, layers)
                    if theirs is None:
                        problems.append(f"{path}:{line}: {target} belongs to no layer")
                    elif theirs not in visible[own]:
                        problems.append(f"{path}:{line}: layer {own} includes {target} of "
                                        f"layer {theirs}, which is not below it")
    return problems


def a_header(source, paths):
    """One header of a layer: the first .h, in name order, under its first folder."""
    for owned in paths:
        full = os.path.join(source, owned)
        if owned.endswith(".h"):
            return owned
        if os.path.isdir(full):
            headers = sorted(f for f in os.listdir(full) if f.endswith(".h"))
            if headers:
                return f"{owned}/{headers[0]}"
    return None


def preprocess_command(entry, probe):
    """The compile command of ENTRY, preprocessing PROBE instead of compiling its file."""
    words = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    out, skip = [], False
    for word in words:
        if skip:
            skip = False
            continue
        if word in ("-o", "-c", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if word in ("-MD", "-MMD") or word == entry["file"]:
            continue
        out.append(word)
    return out + ["-E", "-o", os.devnull, probe]


def check_enforced(source, build, layers, visible):
    with open(os.path.join(build, "compile_commands.json"), encoding="utf-8") as f:
        commands = json.load(f)
    problems = []
    names = [name for name, _, _ in layers]
    with tempfile.TemporaryDirectory() as scratch:
        for name, paths, _ in layers:
            entry = next((e for e in commands
                          if layer_of(os.path.relpath(e["file"], source), layers) == name
                          and "/tests/" not in e["file"]), None)
            if entry is None:
                problems.append(f"layer {name}: no compile command in compile_commands.json")
                continue
            above = next((other for other in names[names.index(name) + 1:]
                          if other not in visible[name]), None)
            cases = [(below, True) for below in names if below in visible[name]]
            if above:
                cases.append((above, False))
            for other, allowed in cases:
                header = a_header(source, next(p for n, p, _ in layers if n == other))
                probe = os.path.join(scratch, f"{name}_{other}.cpp")
                with open(probe, "w", encoding="utf-8") as f:
                    f.write(f'#include "{header}"\n')
                run = subprocess.run(preprocess_command(entry, probe), cwd=entry["directory"],
                                     capture_output=True, text=True)
                if allowed and run.returncode != 0:
                    problems.append(f"layer {name} cannot include {header} of layer {other}, "
                                    f"below it:\n{run.stderr[-600:]}")
                if not allowed and run.returncode == 0:
                    problems.append(f"layer {name} can include {header} of layer {other}, "
                                    "above it: the include trees do not enforce the layers")
    return problems


def check_python_module(build, readelf):
    package = os.path.join(build, "python", "uavmarl")
    if not os.path.isdir(package):
        return []  # the module is not built here (UAVMARL_PYTHON=OFF or no pybind11)
    modules = [f for f in os.listdir(package) if f.startswith("_uavmarl") and f.endswith(".so")]
    problems = []
    for module in modules:
        dynamic = subprocess.run([readelf, "-d", os.path.join(package, module)],
                                 capture_output=True, text=True, check=True).stdout
        needed = re.findall(r"\(NEEDED\).*\[(.*)\]", dynamic)
        for library in needed:
            if re.match(r"libuavmarl_(serve|osm|bench|sweep)\.so", library) or \
               re.match(r"lib(expat|bz2|lz4)\.so", library):
                problems.append(f"python/uavmarl/{module} links {library}, which it does not use")
    return problems


def check_readme(source, layers):
    text = open(os.path.join(source, "README.md"), encoding="utf-8").read()
    section = re.search(r"^## Layout\n(.*?)(?=^## |\Z)", text, re.M | re.S)
    if not section:
        return ["README.md has no \"## Layout\" section"]
    entries = []  # list items, their wrapped lines joined
    for line in section.group(1).splitlines():
        if line.startswith("- "):
            entries.append(line)
        elif line.startswith("  ") and entries:
            entries[-1] += " " + line.strip()
        elif not line.strip() and entries:
            entries.append("")
    listed = []
    for line in entries:
        match = re.match(r"^- \*\*(\w+)\*\* \(([^;)]*)(?:; on ([^)]*))?\)", line)
        if match:
            paths = re.findall(r"`([^`]+)`", match.group(2))
            lower = re.findall(r"`([^`]+)`", match.group(3) or "")
            listed.append((match.group(1), paths, lower))
    problems = []
    if [n for n, _, _ in listed] != [n for n, _, _ in layers]:
        problems.append("README.md's layer list names " + ", ".join(n for n, _, _ in listed) +
                        "; core/CMakeLists.txt declares " + ", ".join(n for n, _, _ in layers))
    for (name, paths, lower), (_, cmake_paths, cmake_lower) in zip(listed, layers):
        if sorted(paths) != sorted(cmake_paths):
            problems.append(f"README.md gives layer {name} the paths {paths}; "
                            f"core/CMakeLists.txt gives {cmake_paths}")
        if sorted(lower) != sorted(cmake_lower):
            problems.append(f"README.md says layer {name} builds on {lower}; "
                            f"core/CMakeLists.txt says {cmake_lower}")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--readelf", default="/usr/bin/readelf")
    args = parser.parse_args()
    cmake = open(os.path.join(args.source, "core", "CMakeLists.txt"), encoding="utf-8").read()
    layers = parse_layers(cmake)
    if len(layers) < 5:
        print(f"core/CMakeLists.txt declares only {len(layers)} layers")
        return 1
    visible = visible_layers(layers)
    problems = check_includes(args.source, layers, visible)
    problems += check_enforced(args.source, args.build, layers, visible)
    problems += check_python_module(args.build, args.readelf or "/usr/bin/readelf")
    problems += check_readme(args.source, layers)
    for problem in problems:
        print(problem)
    print(f"{len(layers)} layers checked: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
