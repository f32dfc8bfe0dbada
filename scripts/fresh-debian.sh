#!/usr/bin/env bash
# Runs the README's two commands, as a new user would, in a brand-new Debian 12 root made
# here with mmdebstrap (--variant=apt: the Essential packages and apt, nothing else), and
# prints each step's time. Run it before changing set-up: a machine that built the project
# before proves nothing, since what was installed by hand there hides what setup.sh lacks.
#
#   scripts/fresh-debian.sh [--keep] [--root DIR] [--deb FILE]
#
# With --deb FILE (a package `cpack -G DEB` made in build/: README.md, "Installing") it runs,
# instead of the README's commands, what a cluster admin does: `apt-get install ./FILE` in
# the new root, then the README's main job with the installed /usr/bin/uavmarl, and `import
# uavmarl` stepping a VecEnv, with no build tree there; the main job's printed evaluation
# must equal the build tree's (it runs here first).
#
# Needs root, network access to the package archive (this machine's apt sources are used),
# about 6 GiB of disk in DIR (default: a new folder under /var/tmp), and 20-30 minutes on
# two cores. --keep leaves the root in place for a look afterwards. Not part of CI, which
# cannot reach the archive for a whole new system; tests/setup/setup_packages_test.py is
# what CI checks instead.
set -euo pipefail
keep=false
root=""
deb=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=true ;;
    --root)
      [ $# -ge 2 ] || { echo "fresh-debian.sh: --root needs a folder" >&2; exit 2; }
      # Absolute before the cd below, so that a relative one does not land in the tree.
      root=$(realpath -m "$2")
      shift ;;
    --deb)
      [ $# -ge 2 ] && [ -f "$2" ] || { echo "fresh-debian.sh: --deb needs a .deb file" >&2; exit 2; }
      deb=$(realpath "$2")
      shift ;;
    *) echo "fresh-debian.sh: unknown option '$1' (allowed: --keep, --root DIR, --deb FILE)" >&2; exit 2 ;;
  esac
  shift
done
cd "$(dirname "$0")/.."
case "$root/" in
  "$PWD"/*) echo "fresh-debian.sh: --root $root is inside the repository; give one outside it" >&2; exit 2 ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "fresh-debian.sh: needs root (mmdebstrap, mount, chroot)" >&2; exit 2; }
# The root is made new and removed at the end (unless --keep): never a folder that holds
# anything already.
if [ -n "$root" ] && [ -e "$root" ] && [ -n "$(ls -A "$root" 2>/dev/null)" ]; then
  echo "fresh-debian.sh: --root $root exists and is not empty; give a new or empty folder" >&2
  exit 2
fi
[ -n "$root" ] || root=$(mktemp -d /var/tmp/uavmarl-fresh.XXXXXX)
mkdir -p "$root"

elapsed() { printf '%s: %d s\n' "$1" "$(($(date +%s) - $2))"; }

if ! command -v mmdebstrap >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq mmdebstrap >/dev/null
fi

mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -R -l "${mounted[i]}" 2>/dev/null || true; done
  if [ "$keep" = false ]; then rm -rf --one-file-system "$root"; else echo "root kept: $root"; fi
}
trap cleanup EXIT

# This machine's apt sources, each file pasted into the root's as it is (one-line or deb822).
mirrors=()
for file in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
  [ -f "$file" ] && grep -qv '^\s*\(#\|$\)' "$file" && mirrors+=("$file")
done
start=$(date +%s)
mmdebstrap --quiet --variant=apt bookworm "$root" "${mirrors[@]}"
elapsed "mmdebstrap --variant=apt bookworm" "$start"

# What an installed system has and a bare root lacks: a name for localhost, a resolver.
printf '127.0.0.1\tlocalhost\n::1\t\tlocalhost ip6-localhost ip6-loopback\n' > "$root/etc/hosts"
cp /etc/resolv.conf "$root/etc/resolv.conf"
# Recursive binds: an installed system has /sys/fs/cgroup and /dev/pts under them, and
# slurmd will not start without the cgroup file system.
for fs in proc sys dev; do
  mkdir -p "$root/$fs"
  mount --rbind "/$fs" "$root/$fs"
  mount --make-rslave "$root/$fs"
  mounted+=("$root/$fs")
done

# The working tree as it is (tracked and untracked files git does not ignore).
mkdir -p "$root/root/uavmarl"
git ls-files -co --exclude-standard -z | tar --null -T - -cf - | tar -xf - -C "$root/root/uavmarl"

if [ -n "$deb" ]; then
  # The package alone: the experiment file of the main job is the one thing taken from the
  # tree, into a folder that holds no build.
  in_root() {
    chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
      bash -c "cd /root/job && $1"
  }
  mkdir -p "$root/root/job/experiments/quick"
  cp experiments/quick/ppo-brussels.ini "$root/root/job/experiments/quick/"
  cp "$deb" "$root/root/job/"
  main_job="uavmarl train --config experiments/quick/ppo-brussels.ini --overwrite"
  # The job's printed results without what the clock decides: progress lines, throughput
  # and wall times.
  figures() { grep -v "^\[\|wall\|s/\|samples\|steps/s" | sed -E 's/ in [0-9.]+ s;/;/'; }
  step_start=$(date +%s)
  (cd "$(mktemp -d)" && mkdir -p experiments/quick && cp "$OLDPWD/experiments/quick/ppo-brussels.ini" experiments/quick/ &&
   "$OLDPWD/build/uavmarl" ${main_job#uavmarl } 2>&1 | figures > /tmp/fresh-debian-deb-tree.txt)
  elapsed "main job in the build tree" "$step_start"
  step_start=$(date +%s)
  in_root "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq ./$(basename "$deb")" \
    > "$root/step.log" 2>&1 || { tail -30 "$root/step.log"; exit 1; }
  elapsed "apt-get install ./$(basename "$deb")" "$step_start"
  step_start=$(date +%s)
  in_root "$main_job" > "$root/step.log" 2>&1 || { tail -30 "$root/step.log"; exit 1; }
  figures < "$root/step.log" > /tmp/fresh-debian-deb-installed.txt
  elapsed "main job with the installed uavmarl" "$step_start"
  status=0
  if diff /tmp/fresh-debian-deb-tree.txt /tmp/fresh-debian-deb-installed.txt; then
    echo "main job: the installed package prints the build tree's figures"
  else
    echo "main job: the installed package's figures differ from the build tree's" >&2
    status=1
  fi
  in_root "python3 -c 'import uavmarl, numpy; e = uavmarl.VecEnv(4, uavmarl.make_config(), seed=0); e.reset(); [e.step(numpy.zeros(e.rewards.shape, numpy.int8)) for _ in range(100)]; print(\"import uavmarl:\", uavmarl.__file__, \"VecEnv stepped\")'" \
    || status=1
  elapsed "all" "$start"
  exit $status
fi

# The README's two commands, exactly as it writes them, one step of each at a time.
mapfile -t commands < <(awk '/^```sh$/{block=1; next} /^```/{block=0} block && !/^#/' README.md | head -2)
[ ${#commands[@]} -eq 2 ] || { echo "fresh-debian.sh: README.md has no two opening commands" >&2; exit 1; }
status=0
step_number=0
for command in "${commands[@]}"; do
  echo "== $command"
  mapfile -t steps < <(sed 's/ && /\n/g' <<< "$command")
  for step in "${steps[@]}"; do
    step_start=$(date +%s)
    # The tests' UAVMARL_REQUIRE_* (as in .ci/run): a test that would skip here fails,
    # with its reason, since skipping is exactly what a new machine must not do.
    if ! chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
         TERM=dumb UAVMARL_REQUIRE_SLURM=1 UAVMARL_REQUIRE_BROWSER=1 UAVMARL_REQUIRE_TOOLS=1 \
         bash -c "cd /root/uavmarl && $step" > "$root/step.log" 2>&1; then
      tail -40 "$root/step.log"
      elapsed "FAILED $step" "$step_start"
      status=1
      break 2
    fi
    tail -16 "$root/step.log"
    cp "$root/step.log" "/tmp/fresh-debian-step-$((++step_number)).log"
    elapsed "$step" "$step_start"
  done
done
elapsed "all" "$start"
exit $status
