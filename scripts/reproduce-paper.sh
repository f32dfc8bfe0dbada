#!/usr/bin/env bash
# Runs every experiment of the paper as sweeps on top of experiments/paper/paper.ini, then
# draws each one's figures and table (results/plot_sweep.py).
#   scripts/reproduce-paper.sh quick [SWEEP OPTIONS]   # experiments/paper-quick: under 30 min on 2 cores
#   scripts/reproduce-paper.sh full  [SWEEP OPTIONS]   # experiments/paper: the paper's budgets
# Extra options go to every sweep (e.g. --threads 16, --shard 0/4). Rerunning skips finished
# cells and resumes interrupted ones.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-quick}"
shift || true
case "$mode" in
  quick) folder=experiments/paper-quick prefix=paper-quick ;;
  full) folder=experiments/paper prefix=paper ;;
  *) echo "usage: scripts/reproduce-paper.sh quick|full [sweep options]" >&2; exit 2 ;;
esac
for experiment in learning-curves fleet-sizes arrival-rates fleet-5-20; do
  [ -f "$folder/$experiment.ini" ] || continue
  echo "== $prefix-$experiment"
  ./build/uavmarl sweep --config experiments/paper/paper.ini --config "$folder/$experiment.ini" "$@"
  /usr/bin/python3 results/plot_sweep.py "results/$prefix-$experiment"
done
