#!/usr/bin/env python3
"""scripts/build.sh after a failed configure: a configure that stops half-way leaves
build/CMakeCache.txt but no build.ninja or Makefile, and the next build.sh must configure
again (and say so) instead of handing ninja a folder with no build file.

Runs the real script on a one-file CMake project in a temporary folder (the script builds
the folder above its own), whose configure fails until a file exists: the first run fails
in configure, the second, once the file is there, configures again and builds.
"""

import pathlib
import shutil
import subprocess
import sys
import tempfile

PROJECT = """cmake_minimum_required(VERSION 3.22)
project(build_script_test LANGUAGES CXX)
if(NOT EXISTS ${CMAKE_SOURCE_DIR}/ready)
  message(FATAL_ERROR "not ready: the first configure fails on purpose")
endif()
add_executable(hello hello.cpp)
"""


def run_build(folder):
    return subprocess.run(["bash", str(folder / "scripts/build.sh")], capture_output=True,
                          text=True, cwd=folder, check=False)


def main():
    source = pathlib.Path(sys.argv[1]).resolve()
    with tempfile.TemporaryDirectory() as work:
        folder = pathlib.Path(work)
        (folder / "scripts").mkdir()
        shutil.copy(source / "scripts/build.sh", folder / "scripts/build.sh")
        (folder / "CMakeLists.txt").write_text(PROJECT)
        (folder / "hello.cpp").write_text("int main() { return 0; }\n")

        first = run_build(folder)
        if first.returncode == 0 or "not ready" not in first.stderr:
            print(f"the first configure should fail:\n{first.stdout}{first.stderr}")
            return 1
        if not (folder / "build/CMakeCache.txt").exists():
            print("the failed configure left no cache: nothing to test")
            return 1

        (folder / "ready").write_text("")
        second = run_build(folder)
        if second.returncode != 0:
            print(f"build.sh after a failed configure exited {second.returncode}:\n"
                  f"{second.stdout}{second.stderr}")
            return 1
        if "configuring again" not in second.stderr:
            print(f"build.sh did not say it configures again:\n{second.stderr}")
            return 1
        if not (folder / "build/hello").exists():
            print("build.sh configured again but built nothing")
            return 1
        third = run_build(folder)  # a finished configuration is kept
        if third.returncode != 0 or "configuring again" in third.stderr:
            print(f"build.sh configured a finished build folder again:\n{third.stderr}")
            return 1
    print("build.sh configures again after a failed configure, and only then")
    return 0


if __name__ == "__main__":
    sys.exit(main())
