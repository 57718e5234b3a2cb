#!/usr/bin/env bash
# One throughput run of the trainer: benchmarks/trainer_throughput_run.sh TREE NAME PRESET [--set k=v ...]
# TREE: a source tree holding src/etcc_agent, src/etcc_sim (and src/etcc_training), config/
# (e.g. `git archive <commit> src config | tar -x -C TREE`); the run dir is $RUNS/NAME (default
# /tmp/etcc_tput). Transport, scheme ours, one torch thread, 1.5 min of wall time, no periodic
# checkpoint, no replay in the final one.
# Writes $RUNS/NAME/cpu.txt: "user_s sys_s wall_s" of the whole process (GNU time).
set -eo pipefail
TREE="$1"; NAME="$2"; PRESET="$3"; shift 3
RUNS="${RUNS:-/tmp/etcc_tput}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/.venv/bin/activate"
set +u; source "$ROOT/install/setup.bash"
mkdir -p "$RUNS"; rm -rf "${RUNS:?}/$NAME"
export PYTHONPATH="$TREE/src/etcc_agent:$TREE/src/etcc_sim:$TREE/src/etcc_training:$PYTHONPATH"
# the trainer's module: etcc_training.train, etcc_agent.training.train in a tree before issue 15
TRAIN=etcc_training.train
[[ -d "$TREE/src/etcc_training" ]] || TRAIN=etcc_agent.training.train
cd "$TREE"
/usr/bin/time -f "%U %S %e" -o "$RUNS/$NAME.cpu" \
  python -m "$TRAIN" --task transport --scheme ours --preset "$PRESET" \
    --run-dir "$RUNS/$NAME" --set threads=1 --set max_minutes=1.5 --set checkpoint_minutes=0 \
    --set checkpoint_replay=false --set progress=false --set episodes=1000000 "$@" \
    > "$RUNS/$NAME.log" 2>&1
mv "$RUNS/$NAME.cpu" "$RUNS/$NAME/cpu.txt"
echo "$NAME: $(cat "$RUNS/$NAME/cpu.txt") (user sys wall s)"
