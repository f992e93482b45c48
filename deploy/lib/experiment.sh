# shellcheck shell=bash
# experiment: the experiment runners under deploy/experiments (Python 3, standard library only),
# e.g. `pioneer-mesh experiment qos-loss --preset smoke`. Each run they make goes through this
# launcher's own up/down in a run folder of its own.

cmd_experiment() {
  local runner
  if [[ "$PMESH_TREE" == source ]]; then
    runner="$ROOT/deploy/experiments/run_experiment.py"
  else
    runner="$ROOT/share/pioneer-mesh/experiments/run_experiment.py"
  fi
  [[ -f "$runner" ]] || die "experiment: no runner at $runner"
  command -v python3 >/dev/null || die "experiment: python3 is not installed (deploy/install-deps.sh)"
  PMESH_BUILD_DIR="${BUILD_DIR:-}" PMESH_BIN_DIR="$BIN" exec python3 "$runner" "$@"
}
