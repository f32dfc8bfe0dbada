#!/usr/bin/env python3
"""The template plug-in (plugins/template/) as a plug-in author meets it, outside the tree.

1. `cmake --install` the build into a temporary prefix;
2. copy plugins/template/ to a folder outside the source tree, configure it against the
   prefix alone (find_package(uavmarl)) and build it;
3. train its algorithm, `spo`, with the installed `uavmarl train --plugin`, and evaluate the
   checkpoint with `uavmarl eval --plugin ... --checkpoint`;
4. run the registry's conformance suite (tests/conformance/) with the plug-in loaded, and
   check that `spo` passed every case;
5. build the same template against a copy of the prefix whose plugin_api.h declares another
   plug-in API version, and check that the installed uavmarl refuses it, exit 2, naming
   both versions;
6. make the Debian package (cpack -G DEB) and check its files and that its Depends, computed
   by dpkg-shlibdeps, name the libraries the binaries link.

Usage: out_of_tree_test.py --source SRC --build BUILD --tests BUILD/tests/uavmarl_tests
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py


def run(command, expect=0, env=None, cwd=None):
    result = subprocess.run(command, capture_output=True, text=True, env=env, cwd=cwd)
    if expect is not None and result.returncode != expect:
        sys.stderr.write(f"$ {' '.join(command)}\nexit {result.returncode}, expected {expect}\n"
                         f"{result.stdout[-3000:]}\n{result.stderr[-3000:]}\n")
        raise SystemExit(1)
    return result


def build_template(source, prefix, where):
    template = os.path.join(where, "template")
    shutil.copytree(os.path.join(source, "plugins", "template"), template)
    build = os.path.join(where, "build")
    run(["cmake", "-S", template, "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}"])
    run(["cmake", "--build", build, "-j", "2"])
    plugin = os.path.join(build, "libuavmarl_spo.so")
    if not os.path.isfile(plugin):
        raise SystemExit(f"the template built no {plugin}")
    return plugin


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--tests", required=True)
    args = parser.parse_args()
    args.source, args.build, args.tests = map(os.path.abspath, (args.source, args.build, args.tests))
    tiny = os.path.join(args.source, "tests", "algorithms", "data")
    with tempfile.TemporaryDirectory(prefix="uavmarl-out-of-tree-") as scratch:
        prefix = os.path.join(scratch, "prefix")
        run(["cmake", "--install", args.build, "--prefix", prefix])
        uavmarl = os.path.join(prefix, "bin", "uavmarl")

        plugin = build_template(args.source, prefix, os.path.join(scratch, "author"))
        world = ["--config", os.path.join(tiny, "tiny.ini"),
                 "--scenario.file", os.path.join(tiny, "tiny_scenario.csv")]
        checkpoint = os.path.join(scratch, "spo.h5")
        run([uavmarl, "train", "--plugin", plugin, "--algo", "spo", *world,
             "--train.env_steps", "4000", "--spo.train_batch_size", "500",
             "--train.workers", "2", "--episodes", "5", "--seed", "3", "--quiet",
             "--out", checkpoint])
        with h5py.File(checkpoint, "r") as f:
            algorithm = f.attrs.get("algorithm", b"")
            algorithm = algorithm.decode() if isinstance(algorithm, bytes) else str(algorithm)
            if "spo" not in algorithm and "train/checkpoint" not in f:
                raise SystemExit(f"{checkpoint} holds no spo checkpoint")
            if len(f["train/curve"]) < 2:
                raise SystemExit("the spo run trained fewer than two iterations")
        evaluation = os.path.join(scratch, "spo-eval.h5")
        run([uavmarl, "eval", "--plugin", plugin, "--checkpoint", checkpoint, *world,
             "--episodes", "5", "--quiet", "--out", evaluation])
        with h5py.File(evaluation, "r") as f:
            if len(f["eval/episodes"]) != 5:
                raise SystemExit("the checkpoint's evaluation holds no 5 episodes")

        env = dict(os.environ, UAVMARL_TEST_PLUGINS=plugin)
        conformance = run([args.tests, "--gtest_filter=Registry/AlgorithmConformance.*spo*"],
                          env=env, expect=None)
        passed = re.findall(r"\[       OK \] Registry/AlgorithmConformance\.\w+/spo", conformance.stdout)
        if conformance.returncode != 0 or len(passed) < 5:
            sys.stderr.write(conformance.stdout[-4000:])
            raise SystemExit(f"spo passed {len(passed)} conformance cases of at least 5")

        # Another plug-in API: the installed headers with the version changed, as a plug-in
        # built against another uavmarl release would have them.
        other = os.path.join(scratch, "prefix-other-api")
        shutil.copytree(prefix, other, symlinks=True)
        api = os.path.join(other, "include", "uavmarl", "plugins", "plugin_api.h")
        text = open(api, encoding="utf-8").read()
        host_version = int(re.search(r"kPluginApiVersion = (\d+);", text).group(1))
        other_version = host_version + 96
        with open(api, "w", encoding="utf-8") as f:
            f.write(text.replace(f"kPluginApiVersion = {host_version};",
                                 f"kPluginApiVersion = {other_version};"))
        stale = build_template(args.source, other, os.path.join(scratch, "other-author"))
        refused = run([uavmarl, "list", "--plugin", stale], expect=2)
        message = refused.stderr
        if str(other_version) not in message or str(host_version) not in message:
            raise SystemExit(f"the refusal names not both versions {other_version} and "
                             f"{host_version}: {message!r}")
        # The Debian package: its files, and dependencies computed from its binaries.
        packages = os.path.join(scratch, "deb")
        run(["cpack", "-G", "DEB", "--config", os.path.join(args.build, "CPackConfig.cmake"),
             "-B", packages], cwd=args.build)
        debs = [f for f in os.listdir(packages) if f.endswith(".deb")]
        if len(debs) != 1:
            raise SystemExit(f"cpack made {debs}, not one .deb")
        deb = os.path.join(packages, debs[0])
        depends = run(["dpkg-deb", "-f", deb, "Depends"]).stdout
        for library_package in ("libtbb", "libhdf5", "libdnnl", "libstdc++6", "python3-numpy"):
            if library_package not in depends:
                raise SystemExit(f"{debs[0]} does not depend on {library_package}: {depends}")
        contents = run(["dpkg-deb", "-c", deb]).stdout
        for path in ("./usr/bin/uavmarl", "./usr/lib/libuavmarl_env.so",
                     "./usr/lib/uavmarl/plugins/libuavmarl_greedy.so",
                     "./usr/include/uavmarl/plugins/plugin_api.h",
                     "./usr/lib/cmake/uavmarl/uavmarlConfig.cmake",
                     "./usr/lib/python3/dist-packages/uavmarl/__init__.py"):
            if path not in contents:
                raise SystemExit(f"{debs[0]} holds no {path}")
        print(f"{debs[0]}: Depends: {depends.strip()}")
        print(f"template plug-in: built against {prefix}, trained, evaluated, passed "
              f"{len(passed)} conformance cases; API {other_version} refused: {message.strip()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
