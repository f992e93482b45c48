# shellcheck shell=bash
# The service-manager commands: up, down, start, stop, restart, status, logs, attach.

# Heartbeats seen on the mesh's domain for its robot within PMESH_STATUS_WAIT seconds, one line
# per service: SERVICE STATE AGE_MS HOST PID MESSAGE (the last sample of each).
mesh_heartbeats() {
  local wait="${1:-${PMESH_STATUS_WAIT:-1.5}}" topic
  topic="$(pmesh_program pmesh-topic)" || return 0
  mesh_common_flags
  local lines svc stamp pid host state msg now
  lines="$("$topic" "${COMMON_FLAGS[@]}" --log-level off echo ServiceStatus --timeout "$wait" 2>/dev/null |
    sed -n 's/.*"service":"\([^"]*\)".*"stamp_ns":\([0-9]*\).*"pid":\([0-9-]*\).*"host":"\([^"]*\)".*"state":"SERVICE_\([A-Z]*\)".*"message":"\(.*\)"}$/\1 \2 \3 \4 \5 \6/p' || true)"
  now="$(date +%s%N)"
  declare -A last=()
  while read -r svc stamp pid host state msg; do
    [[ -n "$svc" ]] && last[$svc]="$svc ${state,,} $(((now - stamp) / 1000000)) $host $pid ${msg:-.}"
  done <<<"$lines"
  for svc in "${!last[@]}"; do echo "${last[$svc]}"; done | sort
}

# The services of those named that already beat for this robot on the domain: another mesh of
# the same robot runs there. (Other services are fine: the other side of a split mesh.)
domain_clashes() {
  local svc _ out=()
  while read -r svc _; do
    [[ -n "$svc" && " $* " == *" $svc "* ]] && out+=("$svc")
  done <<<"$(mesh_heartbeats "${PMESH_PROBE_WAIT:-1.5}")"
  echo "${out[*]}"
}

# A TCP port something listens on (ss; without it, whether a connection is accepted).
port_busy() {
  if command -v ss >/dev/null; then
    [[ -n "$(ss -Hltn "sport = :$1" 2>/dev/null)" ]]
  else
    (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null
  fi
}

running_services() {
  local n out=()
  for n in $(svc_known); do [[ -n "$(svc_pid "$n" 2>/dev/null)" ]] && out+=("$n"); done
  echo "${out[*]}"
}

cmd_up() {
  local profile="${PMESH_PROFILE:-sim}" domain_given=no port_given=no extra_cdds=""
  VAR_OVERRIDE=()
  mesh_load
  local running
  running="$(running_services)"
  if [[ -n "$running" ]]; then
    say "a mesh runs already in $RUN_DIR (profile ${MESH_PROFILE:-?}, domain $MESH_DOMAIN): $running"
    say "stop it first (pioneer-mesh down), or use another run folder (--run-dir)"
    return 1
  fi
  # A new mesh: its settings from the environment and the flags, not from the last one.
  MESH_DOMAIN="${PMESH_DOMAIN:-0}" MESH_ROBOT="${PMESH_ROBOT:-pioneer}" MESH_CDDS="${PMESH_CDDS_CONFIG:-}"
  MESH_SECURITY="${PMESH_SECURITY_DIR:-}"
  while [[ $# -gt 0 ]]; do
    case "$1" in
      --domain) MESH_DOMAIN="$2"; domain_given=yes; shift 2 ;;
      --security) MESH_SECURITY="$(readlink -f "$2")"; shift 2 ;;
      --robot) MESH_ROBOT="$2"; shift 2 ;;
      --cdds-config) extra_cdds="$2"; shift 2 ;;
      --set)
        [[ "${2:-}" == *=* ]] || die "up: --set takes NAME=VALUE"
        VAR_OVERRIDE[${2%%=*}]="${2#*=}"
        [[ "${2%%=*}" == port ]] && port_given=yes
        shift 2 ;;
      -h | --help) usage; exit 0 ;;
      -*) die "up: unknown option '$1' (see: pioneer-mesh help)" ;;
      *) profile="$1"; shift ;;
    esac
  done
  [[ "$MESH_DOMAIN" =~ ^[0-9]+$ && "$MESH_DOMAIN" -le 230 ]] || die "up: domain '$MESH_DOMAIN' is not 0..230"
  [[ -n "$extra_cdds" ]] && MESH_CDDS="$extra_cdds"
  local file
  file="$(profile_path "$profile")"
  profile_load "$file"
  [[ -z "$extra_cdds" && -z "${PMESH_CDDS_CONFIG:-}" ]] && MESH_CDDS="$PROFILE_CDDS"
  [[ -z "$MESH_CDDS" || -f "$MESH_CDDS" ]] || die "up: no Cyclone profile $MESH_CDDS"
  [[ -z "$MESH_SECURITY" || -f "$MESH_SECURITY/governance.p7s" ]] ||
    die "up: $MESH_SECURITY is not a DDS Security set (no governance.p7s; make one with deploy/security/make-security-set)"
  # Another mesh of this robot on the domain would mix with ours: say so, or move.
  local tries=0 clash
  while clash="$(domain_clashes "${PROFILE_SERVICES[@]}")" && [[ -n "$clash" ]]; do
    if [[ $domain_given == yes ]] || ((tries >= 10)); then
      die "up: $clash of robot '$MESH_ROBOT' already run(s) on domain $MESH_DOMAIN (see: pmesh-topic --domain $MESH_DOMAIN echo ServiceStatus); choose another with --domain N or --robot NAME"
    fi
    say "domain $MESH_DOMAIN is in use ($clash of robot '$MESH_ROBOT' run there); trying $((MESH_DOMAIN + 1))"
    MESH_DOMAIN=$((MESH_DOMAIN + 1)) tries=$((tries + 1))
  done
  if [[ -v "VARS[port]" ]]; then
    local port="${VARS[port]}"
    while port_busy "$port"; do
      [[ $port_given == yes ]] && die "up: TCP port $port is in use (ss -ltn 'sport = :$port'); choose another with --set port=N"
      say "TCP port $port is in use; taking $((port + 1))"
      port=$((port + 1))
    done
    VAR_OVERRIDE[port]="$port"
  fi
  profile_load "$file"  # again, with the domain and port as chosen
  local s
  for s in "${PROFILE_SKIPPED[@]}"; do say "skipping $s"; done
  MESH_PROFILE="$profile" MESH_SERVICES="${PROFILE_SERVICES[*]}"
  mkdir -p "$RUN_DIR"
  mesh_save
  say "bringing up profile '$profile' on domain $MESH_DOMAIN, robot '$MESH_ROBOT', Cyclone profile ${MESH_CDDS:-built-in loopback}, run folder $RUN_DIR"
  local name args step
  for step in "${PROFILE_PREPARE[@]}"; do
    read -ra args <<<"$step"
    say "preparing: ${args[*]}"
    if ! "$BIN/${args[0]}" "${args[@]:1}" >>"$RUN_DIR/prepare.log" 2>&1; then
      say "up failed: '${args[*]}' failed (see $RUN_DIR/prepare.log)"
      return 1
    fi
  done
  for name in "${PROFILE_SERVICES[@]}"; do
    read -ra args <<<"${PROFILE_ARGS[$name]}"
    if ! svc_start "$name" "${args[@]}"; then
      say "up failed: $name did not start; stopping what was started"
      cmd_down
      return 1
    fi
  done
  say "up: ${#PROFILE_SERVICES[@]} services running (pioneer-mesh status / logs NAME / down)"
}

cmd_down() {
  mesh_load
  local order name known
  read -ra known <<<"$(svc_known)"
  read -ra order <<<"$(svc_stop_order "${known[@]}")"
  [[ ${#order[@]} -gt 0 ]] || { say "nothing to stop in $RUN_DIR"; return 0; }
  for name in "${order[@]}"; do
    [[ -f "$RUN_DIR/$name.pid" ]] && svc_stop "$name"
  done
  say "down: everything in $RUN_DIR is stopped"
}

# The flags for a service: the given ones, else those it last ran with, else its profile's.
service_args() {
  local name="$1"
  shift
  if [[ $# -gt 0 ]]; then SVC_ARGS=("$@"); return 0; fi
  svc_last_args "$name" && return 0
  profile_load "$(profile_path "${MESH_PROFILE:-sim}")"
  [[ -v "PROFILE_ARGS[$name]" ]] || { SVC_ARGS=(); return 0; }
  read -ra SVC_ARGS <<<"${PROFILE_ARGS[$name]}"
}

cmd_start() {
  [[ $# -ge 1 ]] || die "start: which service? (pioneer-mesh start NAME [FLAGS...])"
  mesh_load
  local name="$1"
  shift
  service_args "$name" "$@"
  [[ -f "$RUN_DIR/mesh.env" ]] || mesh_save
  case " $MESH_SERVICES " in *" $name "*) ;; *) MESH_SERVICES="${MESH_SERVICES:+$MESH_SERVICES }$name"; mesh_save ;; esac
  svc_start "$name" "${SVC_ARGS[@]}"
}

cmd_stop() {
  [[ $# -eq 1 ]] || die "stop: name one service (pioneer-mesh stop NAME)"
  mesh_load
  svc_stop "$1"
}

cmd_restart() {
  [[ $# -ge 1 ]] || die "restart: which service?"
  mesh_load
  local name="$1"
  shift
  service_args "$name" "$@"
  svc_stop "$name"
  svc_start "$name" "${SVC_ARGS[@]}"
}

fmt_duration() {
  local s="$1"
  if ((s >= 3600)); then printf '%dh%02dm' $((s / 3600)) $((s % 3600 / 60))
  elif ((s >= 60)); then printf '%dm%02ds' $((s / 60)) $((s % 60))
  else printf '%ds' "$s"; fi
}

# Each service: running or not, pid, uptime, and its last heartbeat (state, age). Services seen
# on the mesh but not started here (on another host, or by hand) are listed too. Exit code 3
# when a service started here is down (like systemctl is-active).
cmd_status() {
  mesh_load
  local beats known name pid since hb rc=0 now checked
  declare -A pids=() ups=()
  known="$(svc_known)"
  # The processes first (that is the verdict), then a second or so of listening for heartbeats.
  printf -v now '%(%s)T' -1
  printf -v checked '%(%T)T.%s' -1 "${EPOCHREALTIME#*.}"
  checked="${checked:0:12}"
  for name in $known; do
    svc_pid_of "$name"
    pid="$SVC_PID"
    pids[$name]="$pid" ups[$name]="-"
    if [[ -n "$pid" ]]; then
      since="$now"
      [[ -f "$RUN_DIR/$name.since" ]] && read -r since <"$RUN_DIR/$name.since"
      ups[$name]="$(fmt_duration $((now - since)))"
    else
      rc=3
    fi
  done
  beats="$(mesh_heartbeats)"
  say "run folder $RUN_DIR, profile ${MESH_PROFILE:-none}, domain $MESH_DOMAIN, robot '$MESH_ROBOT'"
  say "processes checked at $checked, then heartbeats heard for ${PMESH_STATUS_WAIT:-1.5} s"
  printf '%-18s %-9s %-8s %-8s %-24s %s\n' SERVICE PROCESS PID UPTIME HEARTBEAT MESSAGE
  for name in $known; do
    pid="${pids[$name]}"
    hb="$(grep "^$name " <<<"$beats" || true)"
    printf '%-18s %-9s %-8s %-8s %-24s %s\n' "$name" "$([[ -n "$pid" ]] && echo running || echo down)" \
      "${pid:--}" "${ups[$name]}" "$(heartbeat_column "$hb")" "$(cut -d' ' -f6- <<<"$hb")"
  done
  while read -r name _; do
    [[ -z "$name" || " $known " == *" $name "* ]] && continue
    hb="$(grep "^$name " <<<"$beats")"
    printf '%-18s %-9s %-8s %-8s %-24s %s\n' "$name" elsewhere "$(cut -d' ' -f5 <<<"$hb")" "-" \
      "$(heartbeat_column "$hb")" "on $(cut -d' ' -f4 <<<"$hb"): $(cut -d' ' -f6- <<<"$hb")"
  done <<<"$beats"
  return $rc
}

heartbeat_column() {  # "STATE, AGE ago" from a heartbeat line, or "none"
  [[ -n "$1" ]] || { echo none; return; }
  local state age
  state="$(cut -d' ' -f2 <<<"$1")" age="$(cut -d' ' -f3 <<<"$1")"
  printf '%s, %d.%01ds ago' "$state" $((age / 1000)) $((age % 1000 / 100))
}

cmd_logs() {
  [[ $# -ge 1 ]] || die "logs: which service? (pioneer-mesh logs NAME [-f])"
  local log="$RUN_DIR/$1.log"
  [[ -f "$log" ]] || die "logs: no log for $1 in $RUN_DIR"
  if [[ "${2:-}" == -f ]]; then exec tail -n 30 -F "$log"; else tail -n "${PMESH_LOG_LINES:-50}" "$log"; fi
}

cmd_attach() {
  local name="${1:-pioneer-dashboard}"
  tmux_cmd has-session -t "$name" 2>/dev/null || die "attach: $name is not running in a terminal session of $RUN_DIR"
  say "detach with Ctrl-b d (the service keeps running)"
  exec tmux -L "$(tmux_socket)" -f /dev/null attach -t "$name"
}
