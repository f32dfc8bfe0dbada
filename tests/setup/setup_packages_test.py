#!/usr/bin/env python3
"""Every file the build, the tests and the documented commands use comes from a package that
scripts/setup.sh installs, or from a hard dependency of one, or from a minimal Debian 12.

A machine that built the project before may hold packages that were installed by hand, so a
green build there proves nothing about set-up (the OpenCL headers oneDNN's CMake package
looks for arrived that way, as a Recommends of libdnnl-dev that setup.sh never installs).
This test asks dpkg which package owns each file that was used, and fails, naming the package
and the file, for each one outside

    closure(setup.sh's packages + the Essential packages + apt)

where the closure follows Depends and Pre-Depends recursively (Recommends and Suggests do
not count: `apt-get install --no-install-recommends` does not bring them), and a choice
`a | b` counts as `a` unless `b` is in the closure already, as apt chooses.

What "used" means, each read from what the build and the tests themselves record:
  - headers: the compiler's dependency log (ninja's .ninja_deps, or the .d files of make);
  - libraries: every ELF the build made, through ldd, and every library on a link line;
  - configure: every file CMake read (build.ninja's re-run dependencies, or
    CMakeFiles/Makefile.cmake), and every path CMake found and cached (CMakeCache.txt),
    which is where find_package(OpenCL) leaves libOpenCL.so;
  - programs the tests run: tests/CMakeLists.txt finds each with find_program
    (UAVMARL_TEST_PROGRAM_*), so they are cached paths too, and the C++ tests run them
    only through those paths (tests/support/programs.h);
  - programs the documented commands run: the first word of each command in the sh blocks
    of every Markdown file in the repository, looked up on PATH;
  - Python modules: every module that the Python files under tests/, experiments/,
    results/ and plugins/python/ import outside a try (an import inside a try that catches
    ImportError is optional by design), imported in /usr/bin/python3 with the file of every
    module it loads as a result.

Exceptions, each with its reason, are in EXCEPTIONS below. Exits 0 when all is covered, 1
with one line per uncovered file, 2 when it cannot run (no dpkg, say).
"""

import argparse
import ast
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

# Files no package owns whose absence on a fresh machine cannot break the project.
EXCEPTIONS = {
    # Made by ldconfig from the libraries present, on every Debian system.
    "/etc/ld.so.cache": "made by ldconfig on every system",
    # GTestConfig.cmake includes these OPTIONAL: read where libgmock-dev happens to be
    # installed, skipped where it is not. The tests use no gmock (no gmock header is in the
    # dependency log, which this check would see).
    "/usr/lib/x86_64-linux-gnu/cmake/GTest/GMockTargets.cmake": "included OPTIONAL",
    "/usr/lib/x86_64-linux-gnu/cmake/GTest/GMockTargets-none.cmake": "included OPTIONAL",
    "/usr/lib/x86_64-linux-gnu/cmake/GTest/GMockTargets-release.cmake": "included OPTIONAL",
}
# Path prefixes that are not files of the machine but of this session or this build.
VIRTUAL_PREFIXES = ("/proc/", "/sys/", "/dev/", "/tmp/")

SHELL_WORDS = {
    "cd", "export", "set", "if", "then", "else", "fi", "for", "do", "done", "while", "case",
    "esac", "exit", "echo", "exec", "source", ".", "[", "]", "[[", "test", "true", "false",
    "read", "shift", "local", "return", "wait", "trap", "time", "eval", "unset", "jid",
    "printf", "{", "}", "(", ")", "!",
}


def run(command, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, check=False, **kwargs)


# --- dpkg's database ------------------------------------------------------------------------

def parse_relations(field):
    """Depends-style field -> list of alternative groups, each a list of package names."""
    groups = []
    for group in field.split(","):
        group = group.strip()
        if not group:
            continue
        names = []
        for alternative in group.split("|"):
            name = re.sub(r"\(.*?\)|\[.*?\]|<.*?>", "", alternative).strip()
            name = name.split(":")[0]  # foo:any, foo:amd64
            if name:
                names.append(name)
        groups.append(names)
    return groups


class Dpkg:
    def __init__(self):
        fields = "${Package}\\t${db:Status-Abbrev}\\t${Essential}\\t${Depends}\\t" \
                 "${Pre-Depends}\\t${Provides}\\n"
        out = run(["dpkg-query", "-W", "-f", fields])
        if out.returncode != 0:
            raise RuntimeError("dpkg-query failed: " + out.stderr.strip())
        self.installed = set()
        self.essential = set()
        self.depends = {}
        self.providers = {}
        for line in out.stdout.splitlines():
            package, status, essential, depends, pre_depends, provides = line.split("\t")
            if not status.startswith("ii"):
                continue
            self.installed.add(package)
            if essential == "yes":
                self.essential.add(package)
            self.depends[package] = parse_relations(pre_depends) + parse_relations(depends)
            for group in parse_relations(provides):
                for virtual in group:
                    self.providers.setdefault(virtual, set()).add(package)
        self.owners = {}
        info = Path("/var/lib/dpkg/info")
        for listing in info.glob("*.list"):
            package = listing.stem.split(":")[0]
            if package not in self.installed:
                continue
            for path in listing.read_text(errors="replace").splitlines():
                self.owners.setdefault(path, set()).add(package)

    def satisfiers(self, name):
        """The installed packages that satisfy a dependency on `name` (real or virtual)."""
        found = set()
        if name in self.installed:
            found.add(name)
        found |= self.providers.get(name, set()) & self.installed
        return found

    def closure(self, roots):
        have = set()
        # Alternatives are settled once nothing else is left, so that `a | b` sees b when
        # b comes in through another package, as apt's resolver would.
        pending = list(roots)
        deferred = []
        while pending or deferred:
            if not pending:
                group = deferred.pop(0)
                if any(self.satisfiers(name) & have for name in group):
                    continue
                pending.extend(self.satisfiers(group[0]))
                continue
            package = pending.pop()
            if package in have or package not in self.installed:
                continue
            have.add(package)
            for group in self.depends.get(package, []):
                if len(group) == 1:
                    pending.extend(self.satisfiers(group[0]))
                else:
                    deferred.append(group)
        return have

    def owners_of(self, path):
        """Owners of a path as dpkg recorded it, whichever side of merged /usr it names."""
        for candidate in path_aliases(path):
            if candidate in self.owners:
                return self.owners[candidate]
        return set()


def path_aliases(path):
    """A path and its names on the other side of Debian's merged /usr (/bin = /usr/bin ...)."""
    names = [path]
    for top in ("bin", "sbin", "lib", "lib32", "lib64", "libx32"):
        if path.startswith(f"/usr/{top}/"):
            names.append(path[4:])
        elif path.startswith(f"/{top}/"):
            names.append("/usr" + path)
    return names


# --- what the build used --------------------------------------------------------------------

def ninja_escape_split(text):
    """Splits a ninja path list at unescaped spaces, undoing $ escapes."""
    paths, current, i = [], "", 0
    while i < len(text):
        c = text[i]
        if c == "$" and i + 1 < len(text):
            current += text[i + 1] if text[i + 1] in " :$" else ""
            i += 2
            continue
        if c == " ":
            if current:
                paths.append(current)
            current = ""
        else:
            current += c
        i += 1
    if current:
        paths.append(current)
    return paths


def configure_inputs(build):
    ninja_file = build / "build.ninja"
    if ninja_file.exists():
        text = ninja_file.read_text(errors="replace").replace("$\n", "")
        for line in text.splitlines():
            if line.startswith("build build.ninja") and "RERUN_CMAKE" in line:
                return ninja_escape_split(line.split("|", 1)[1]) if "|" in line else []
        return []
    makefile = build / "CMakeFiles" / "Makefile.cmake"
    if makefile.exists():
        text = makefile.read_text(errors="replace")
        block = re.search(r"set\(CMAKE_MAKEFILE_DEPENDS(.*?)\)", text, re.S)
        if block:
            return re.findall(r'"([^"]+)"', block.group(1))
    return []


def cached_paths(build):
    """Every absolute path CMake cached (found programs, libraries, include folders)."""
    paths = []
    for line in (build / "CMakeCache.txt").read_text(errors="replace").splitlines():
        match = re.match(r"^([A-Za-z0-9_.+-]+):([A-Z]+)=(.*)$", line)
        if not match:
            continue
        for value in match.group(3).split(";"):
            value = value.strip()
            if value.startswith("/") and os.path.exists(value):
                paths.append(value)
    return paths


def compiled_headers(build):
    if (build / ".ninja_deps").exists() and shutil.which("ninja"):
        out = run(["ninja", "-C", str(build), "-t", "deps"])
        return [line.strip() for line in out.stdout.splitlines()
                if line.startswith("    ") and line.strip().startswith("/")]
    headers = []
    for depfile in build.rglob("*.d"):
        text = depfile.read_text(errors="replace").replace("\\\n", " ")
        for token in text.split():
            if token.startswith("/") and not token.endswith(":"):
                headers.append(token)
    return headers


def is_elf(path):
    try:
        with open(path, "rb") as f:
            return f.read(4) == b"\x7fELF"
    except OSError:
        return False


def linked_libraries(build):
    libraries = []
    for path in build.rglob("*"):
        if not path.is_file() or path.suffix in (".o", ".a") or not is_elf(path):
            continue
        out = run(["ldd", str(path)])
        for line in out.stdout.splitlines():
            match = re.search(r"=>\s+(/\S+)", line) or re.match(r"\s*(/\S+)\s+\(", line)
            if match:
                libraries.append(match.group(1))
    commands = ""
    if (build / "build.ninja").exists() and shutil.which("ninja"):
        commands = run(["ninja", "-C", str(build), "-t", "commands"]).stdout
    else:
        for link in build.rglob("link.txt"):
            commands += link.read_text(errors="replace") + "\n"
    for token in commands.split():
        if token.startswith("/") and re.search(r"\.(so(\.\d+)*|a)$", token):
            libraries.append(token)
        elif token.startswith("-l") and len(token) > 2:
            name = token[2:]
            for candidate in (f"lib{name}.so", f"lib{name}.a"):
                found = run(["g++", f"-print-file-name={candidate}"]).stdout.strip()
                if found.startswith("/"):
                    libraries.append(found)
                    break
    return libraries


# --- what the documented commands and the Python files use ----------------------------------

def documented_programs(source):
    """(program, where) for the first word of each command in the docs' sh blocks."""
    found = []
    for doc in sorted(source.rglob("*.md")):
        if any(part.startswith(".") or part.startswith("build") for part in
               doc.relative_to(source).parts):
            continue
        in_block = False
        lines = doc.read_text(errors="replace").splitlines()
        number = 0
        while number < len(lines):
            line = lines[number]
            number += 1
            start = number
            if line.startswith("```"):
                in_block = line.strip() in ("```sh", "```bash", "```console", "```shell")
                continue
            if not in_block:
                continue
            while line.endswith("\\") and number < len(lines):
                line = line[:-1] + " " + lines[number]
                number += 1
            for word in command_words(line):
                if word in SHELL_WORDS or word.startswith(("-", "$", "<", ">")):
                    continue
                if word.startswith((".", "build/", "scripts/", "experiments/")) or \
                        word == "uavmarl" or not re.match(r"^[A-Za-z0-9_./+-]+$", word):
                    continue  # the project's own programs and paths
                found.append((word, f"{doc.relative_to(source)}:{start}"))
    return found


def command_words(line):
    """The first word of each command on a shell line (after &&, ||, |, ;, or a paren)."""
    lexer = shlex.shlex(line, posix=True, punctuation_chars=True)
    lexer.whitespace_split = True
    lexer.commenters = "#"
    try:
        tokens = list(lexer)
    except ValueError:  # a quote closed on a later line
        return []
    words, starts_command = [], True
    for token in tokens:
        if token in ("&&", "||", "|", ";", "(", ")", "&", ";;"):
            starts_command = True
            continue
        if starts_command and re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", token):
            continue  # VAR=value before a command
        if starts_command:
            words.append(token)
        starts_command = False
    return words


def optional_import_nodes(tree):
    """Import nodes inside a try whose handlers catch ImportError (optional by design)."""
    optional = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Try):
            catches = set()
            for handler in node.handlers:
                if handler.type is None:
                    catches.add("ImportError")
                for name in ast.walk(handler.type) if handler.type else []:
                    if isinstance(name, ast.Name):
                        catches.add(name.id)
            if catches & {"ImportError", "ModuleNotFoundError", "Exception"}:
                for inner in node.body:
                    for sub in ast.walk(inner):
                        if isinstance(sub, (ast.Import, ast.ImportFrom)):
                            optional.add(id(sub))
    return optional


def imported_modules(source):
    """(top-level module, file) for every non-optional import in the project's Python."""
    files = []
    for folder in ("tests", "experiments", "results", "plugins/python", "scripts"):
        files += sorted((source / folder).rglob("*.py"))
    local = {f.stem for f in files} | {p.name for f in files for p in f.parents}
    modules = []
    for path in files:
        tree = ast.parse(path.read_text(errors="replace"), str(path))
        optional = optional_import_nodes(tree)
        for node in ast.walk(tree):
            if id(node) in optional:
                continue
            names = []
            if isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            for name in names:
                top = name.split(".")[0]
                if top not in local and top != "uavmarl" and top != "__future__":
                    modules.append((name, str(path.relative_to(source))))
    return modules


MODULE_PROBE = r"""
import importlib, sys
# Modules the interpreter loaded by itself (site, .pth hooks of whatever is installed) are
# not the project's imports.
at_start = set(sys.modules)
failed = []
for name in sys.argv[1:]:
    try:
        importlib.import_module(name)
    except Exception as error:
        failed.append(f"{name}: {error}")
for name, module in list(sys.modules.items()):
    if name in at_start:
        continue
    path = getattr(module, "__file__", None)
    if path:
        print("FILE", path)
for line in failed:
    print("FAILED", line)
"""


def module_files(python, modules):
    names = sorted({name for name, _ in modules})
    out = run([python, "-c", MODULE_PROBE] + names, env={**os.environ, "MPLBACKEND": "Agg"})
    files, failed = [], []
    for line in out.stdout.splitlines():
        if line.startswith("FILE "):
            files.append(line[5:])
        elif line.startswith("FAILED "):
            failed.append(line[7:])
    return files, failed


# --- the check ------------------------------------------------------------------------------

def setup_packages(setup_script):
    out = run(["bash", str(setup_script), "--list"])
    if out.returncode != 0:
        raise RuntimeError(f"{setup_script} --list failed: {out.stderr.strip()}")
    return out.stdout.split()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True, type=Path)
    parser.add_argument("--source", required=True, type=Path)
    parser.add_argument("--python", default="/usr/bin/python3")
    parser.add_argument("--without", action="append", default=[],
                        help="leave this package out of setup.sh's list (to test the test)")
    args = parser.parse_args()
    build, source = args.build.resolve(), args.source.resolve()
    if not shutil.which("dpkg-query"):
        print("setup_packages: dpkg-query not found: this check needs a Debian system")
        return 2

    dpkg = Dpkg()
    roots = [p for p in setup_packages(source / "scripts/setup.sh") if p not in args.without]
    not_installed = [p for p in roots if p not in dpkg.installed]
    baseline = dpkg.closure(dpkg.essential | {"apt"})
    covered = dpkg.closure(set(roots) | dpkg.essential | {"apt"})

    uses = []  # (path, what used it)
    uses += [(p, "configure read it") for p in configure_inputs(build)]
    uses += [(p, "CMake found and cached it") for p in cached_paths(build)]
    uses += [(p, "compiled in") for p in compiled_headers(build)]
    uses += [(p, "linked") for p in linked_libraries(build)]
    problems = [f"setup.sh installs {p}, which is not installed here: run scripts/setup.sh"
                for p in not_installed]
    for program, where in documented_programs(source):
        path = shutil.which(program)
        if path is None:
            problems.append(f"{where} runs `{program}`, which is not on PATH")
        else:
            uses.append((path, f"{where} runs it"))
    modules = imported_modules(source)
    files, failed = module_files(args.python, modules)
    for line in failed:
        problems.append(f"{args.python} cannot import {line}")
    uses += [(f, "a Python module the project imports") for f in files]

    checked = set()
    for path, why in uses:
        if path in checked or path.startswith(VIRTUAL_PREFIXES) or path in EXCEPTIONS:
            continue
        checked.add(path)
        real = os.path.realpath(path)
        if real.startswith((str(source) + "/", str(build) + "/")) or \
                path.startswith((str(source) + "/", str(build) + "/")):
            continue  # the project's own files
        if os.path.isdir(real):
            owners = dpkg.owners_of(path) or dpkg.owners_of(real)
            if owners and not owners & covered:
                problems.append(f"{path} ({why}): folder of {', '.join(sorted(owners))}, "
                                "none of which setup.sh brings")
            continue
        # The path as used (a symlink such as libOpenCL.so belongs to the -dev package),
        # then the file it leads to, which may have been made by update-alternatives.
        for name in dict.fromkeys([path, real]):
            owners = dpkg.owners_of(name)
            if not owners:
                continue
            if not owners & covered:
                problems.append(f"{name} ({why}): from {', '.join(sorted(owners))}, which "
                                "setup.sh neither installs nor gets as a hard dependency")
            break
        else:
            problems.append(f"{path} ({why}): no Debian package owns it (installed by hand?)")

    print(f"setup_packages: {len(checked)} files checked against {len(covered)} packages "
          f"({len(roots)} from setup.sh, {len(baseline)} from a minimal Debian, the rest "
          "their hard dependencies)")
    for problem in sorted(set(problems)):
        print("  missing:", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RuntimeError as error:
        print(f"setup_packages: {error}")
        sys.exit(2)
