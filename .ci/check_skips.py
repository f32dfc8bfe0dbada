#!/usr/bin/env python3
"""Fails CI for every test ctest skipped whose skip this machine cannot excuse.

A skipped real-world test is an untested feature: the Slurm, browser and tool tests fail
outright under the UAVMARL_REQUIRE_* variables that .ci/run sets, and this catches any
other test that learns to skip. The only skips allowed are those that depend on the CPU or
on running as root, which no package can change; each is named here with its reason.
Reads the log of `ctest --output-on-failure` (its "The following tests did not run" list)
from the file given, or standard input.
"""
import os
import re
import sys


def cpu_flags():
    with open("/proc/cpuinfo") as cpuinfo:
        for line in cpuinfo:
            if line.startswith("flags"):
                return set(line.split(":", 1)[1].split())
    return set()


FLAGS = cpu_flags()
# (test name pattern, reason, whether this machine gives the reason)
ALLOWED = [
    # nn.precision = bf16 needs bf16 dot products (core/nn/precision.h); elsewhere its tests skip.
    (r"Bf16", "CPU without avx512_bf16 or AMX, which bf16 products need",
     "avx512_bf16" not in FLAGS and "amx_bf16" not in FLAGS),
    (r"^OthersBlock\.", "CPU without AVX2: the scalar others block runs", "avx2" not in FLAGS),
    # Root reads any file whatever its mode; CI runs as root.
    (r"^ApplyIniFile\.UnreadableFile$", "running as root: file permissions are not enforced",
     os.geteuid() == 0),
]


def main():
    log = open(sys.argv[1]).read() if len(sys.argv) > 1 else sys.stdin.read()
    if not re.search(r"^\d+% tests passed, \d+ tests failed out of \d+", log, re.M):
        print("check_skips: the log holds no ctest summary: the tests did not run")
        return 1
    skipped = re.findall(r"^\s*\d+\s+-\s+(\S+).*\(Skipped\)\s*$", log, re.M)
    bad = []
    for name in skipped:
        reason = next((why for pattern, why, here in ALLOWED if here and re.search(pattern, name)),
                      None)
        if reason is None:
            bad.append(name)
        else:
            print(f"check_skips: {name} skipped ({reason})")
    for name in bad:
        print(f"check_skips: {name} was skipped, and nothing about this machine excuses it")
    print(f"check_skips: {len(skipped)} skipped, {len(bad)} not allowed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
