# shellcheck shell=bash
# demo: the sim profile brought up in build/demo with the same pieces as `up`, then either the
# dashboard in this terminal or a fixed number of simulated seconds, then down and a summary.

cmd_demo() {
  local world="$WORLDS_DIR/corridor.yaml" duration=60 dashboard=auto up_args=()
  while [[ $# -gt 0 ]]; do
    case "$1" in
      --world) world="$2"; shift 2 ;;
      --duration) duration="$2"; shift 2 ;;
      --domain) up_args+=(--domain "$2"); shift 2 ;;
      --no-dashboard) dashboard=no; shift ;;
      -h | --help) usage; exit 0 ;;
      *) die "demo: unknown option '$1' (see: pioneer-mesh help)" ;;
    esac
  done
  if [[ "$PMESH_TREE" == source && -z "${PMESH_SKIP_BUILD:-}" ]]; then install_and_build; fi
  [[ -n "${RUN_DIR_GIVEN:-}" ]] || RUN_DIR="${BUILD_DIR:-$RUN_DIR_DEFAULT}/demo"
  local interactive=no
  [[ -t 0 && -t 1 && "$dashboard" != no && -x "$BIN/pioneer-dashboard" ]] && interactive=yes
  local sim_extra="--trajectory-png $RUN_DIR/trajectory.png"
  [[ "$interactive" == no ]] && sim_extra+=" --duration $duration"
  rm -f "$RUN_DIR/trajectory.png"
  trap 'cmd_down >/dev/null' EXIT
  trap 'exit 130' INT TERM
  cmd_up sim "${up_args[@]}" --set world="$world" --set sim_extra="$sim_extra" || die "demo: the mesh did not come up"
  if [[ "$interactive" == yes ]]; then
    say "opening the dashboard; press q to quit and stop the mesh"
    mesh_common_flags
    "$BIN/pioneer-dashboard" "${COMMON_FLAGS[@]}" --log-file "$RUN_DIR/pioneer-dashboard.log" || true
  else
    say "running $duration simulated seconds without a terminal (logs in $RUN_DIR)"
    # The stereo figures come from the mesh's own topics: pmesh-probe watches the whole run
    # (window from the first SimTruth) and prints them when stopped.
    local probe_pid=""
    if [[ -x "$BIN/pmesh-probe" ]]; then
      mesh_common_flags
      "$BIN/pmesh-probe" "${COMMON_FLAGS[@]}" --out "$RUN_DIR/probe.json" --warmup 0 \
        --duration "$duration" >"$RUN_DIR/pmesh-probe.log" 2>&1 &
      probe_pid=$!
    fi
    local pid
    pid="$(svc_pid pioneer-sim 2>/dev/null)"
    while [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; do sleep 0.5; done
    if [[ -n "$probe_pid" ]]; then
      kill -TERM "$probe_pid" 2>/dev/null || true
      wait "$probe_pid" 2>/dev/null || true
    fi
  fi
  cmd_down
  trap - EXIT
  say "summary:"
  grep -h -i "summary" "$RUN_DIR/pioneer-sim.log" | tail -1 | sed 's/^/  /' || say "  (pioneer-sim printed no summary; see $RUN_DIR/pioneer-sim.log)"
  if [[ -f "$RUN_DIR/pmesh-probe.log" ]]; then
    grep -h "stereo summary:" "$RUN_DIR/pmesh-probe.log" | tail -1 | sed 's/^.*stereo summary: /  stereo: /' ||
      say "  (pmesh-probe printed no stereo summary; see $RUN_DIR/pmesh-probe.log)"
  fi
  [[ -f "$RUN_DIR/trajectory.png" ]] && say "trajectory picture: $RUN_DIR/trajectory.png"
  return 0
}
