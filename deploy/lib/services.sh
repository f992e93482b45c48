# shellcheck shell=bash
# One service of the mesh as the launcher sees it: a process it started in the background, with
# a pid file, a log and the command line it was started with, all in the run folder:
#
#   RUN_DIR/NAME.pid    the pid (removed when the service is stopped or found gone)
#   RUN_DIR/NAME.log    stdout and stderr, appended across restarts
#   RUN_DIR/NAME.args   the flags it was started with (shell-quoted), for restart
#   RUN_DIR/NAME.since  when it was started (seconds since the epoch)
#   RUN_DIR/mesh.env    the mesh's settings (profile, domain, robot, Cyclone profile, services)
#
# No daemon: every command reads these files and the process table afresh. A service runs in a
# session of its own (setsid) so that a Ctrl-C in the terminal that ran `up` does not reach it.
# Terminal programs (the dashboard) run in a detached tmux session on a private server whose
# socket is in the run folder; `pioneer-mesh attach` shows them.

# Programs that need a terminal.
TTY_SERVICES=" pioneer-dashboard "
# Text a program prints when it is ready for the next one to start (none: alive is enough).
declare -A READY_TEXT=([pioneer-sim]="pioneer-sim ready:")
# SIGTERM, then this many seconds, then SIGKILL.
STOP_DEADLINE="${PMESH_STOP_DEADLINE:-10}"

svc_is_tty() { [[ "$TTY_SERVICES" == *" $1 "* ]]; }
tmux_socket() { echo "pmesh-$(id -u)-$(cksum <<<"$RUN_DIR" | cut -d' ' -f1)"; }
tmux_cmd() { tmux -L "$(tmux_socket)" -f /dev/null "$@"; }

# The mesh settings: MESH_DOMAIN, MESH_ROBOT, MESH_CDDS (file or empty), MESH_SECURITY (a DDS
# Security set made by deploy/security/make-security-set, or empty), MESH_PROFILE, MESH_SERVICES
# (start order). Defaults when no mesh.env exists.
mesh_load() {
  MESH_DOMAIN="${PMESH_DOMAIN:-0}" MESH_ROBOT="${PMESH_ROBOT:-pioneer}" MESH_CDDS="${PMESH_CDDS_CONFIG:-}"
  MESH_SECURITY="${PMESH_SECURITY_DIR:-}"
  MESH_PROFILE="" MESH_SERVICES=""
  # shellcheck source=/dev/null
  [[ -f "$RUN_DIR/mesh.env" ]] && source "$RUN_DIR/mesh.env"
  return 0
}
mesh_save() {
  mkdir -p "$RUN_DIR"
  {
    printf 'MESH_PROFILE=%q\nMESH_DOMAIN=%q\nMESH_ROBOT=%q\n' "$MESH_PROFILE" "$MESH_DOMAIN" "$MESH_ROBOT"
    printf 'MESH_CDDS=%q\nMESH_SERVICES=%q\n' "$MESH_CDDS" "$MESH_SERVICES"
    printf 'MESH_SECURITY=%q\n' "$MESH_SECURITY"
  } >"$RUN_DIR/mesh.env"
}

# The flags every program of this mesh gets.
mesh_common_flags() {
  COMMON_FLAGS=(--domain "$MESH_DOMAIN" --robot "$MESH_ROBOT")
  [[ -n "$MESH_CDDS" ]] && COMMON_FLAGS+=(--cdds-config "$MESH_CDDS")
  # Each program takes its own identity from the set (named as the program).
  [[ -n "${MESH_SECURITY:-}" ]] && COMMON_FLAGS+=(--security "$MESH_SECURITY")
  return 0
}

# SVC_PID := the pid of a running service, or "". A pid file whose process is gone (or is now
# another program) is stale: it is reported on stderr and removed. No forks: `status` runs it
# for every service and should see a death within a heartbeat.
svc_pid_of() {
  local name="$1" file="$RUN_DIR/$1.pid" pid="" argv0=""
  SVC_PID=""
  [[ -f "$file" ]] || return 0
  read -r pid <"$file" 2>/dev/null || true
  if [[ "$pid" =~ ^[0-9]+$ && -r "/proc/$pid/cmdline" ]]; then
    IFS= read -r -d '' argv0 <"/proc/$pid/cmdline" 2>/dev/null || true
    # setsid: the moment between fork and exec.
    if [[ "${argv0##*/}" == "$name" || "${argv0##*/}" == setsid ]]; then
      SVC_PID="$pid"
      return 0
    fi
  fi
  say "$name: not running any more (pid ${pid:-?} is gone): stale pid file removed" >&2
  rm -f "$file" "$RUN_DIR/$name.since"
}

# Prints the pid of a running service, or nothing (see svc_pid_of).
svc_pid() {
  svc_pid_of "$1"
  [[ -z "$SVC_PID" ]] || echo "$SVC_PID"
}

# svc_start NAME [FLAGS...]: starts NAME with the mesh's common flags plus FLAGS, unless it runs.
svc_start() {
  local name="$1"
  shift
  local pid
  pid="$(svc_pid "$name")"
  if [[ -n "$pid" ]]; then
    say "$name is already running (pid $pid)"
    return 0
  fi
  local prog
  prog="$(pmesh_program "$name")" || return 1
  mkdir -p "$RUN_DIR"
  mesh_common_flags
  local log="$RUN_DIR/$name.log"
  if (($#)); then printf '%q ' "$@"; fi >"$RUN_DIR/$name.args"
  printf '\n=== %s: %s %s\n' "$(date '+%F %T')" "$name" "$*" >>"$log"
  if svc_is_tty "$name"; then
    command -v tmux >/dev/null || { say "$name needs a terminal and tmux is not installed: not started"; return 1; }
    local cmd
    # Its stderr to the log too, so that a start-up error is not lost with the pane.
    cmd="exec $(printf '%q ' "$prog" "${COMMON_FLAGS[@]}" "$@" --log-file "$log") 2>>$(printf '%q' "$log")"
    tmux_cmd kill-session -t "$name" 2>/dev/null || true
    tmux_cmd new-session -d -s "$name" -x 120 -y 40 "$cmd" || { say "$name: tmux failed"; return 1; }
    pid="$(tmux_cmd display-message -p -t "$name" '#{pane_pid}' 2>/dev/null || true)"
    [[ -n "$pid" ]] || pid=0  # the pane is gone already: svc_wait_ready shows the log
  else
    setsid "$prog" "${COMMON_FLAGS[@]}" "$@" </dev/null >>"$log" 2>&1 &
    pid=$!
  fi
  echo "$pid" >"$RUN_DIR/$name.pid"
  date +%s >"$RUN_DIR/$name.since"
  svc_wait_ready "$name" "$pid" "$log" || return 1
  say "started $name (pid $pid, log $log)$(svc_is_tty "$name" && echo '; see it with: pioneer-mesh attach')"
}

# The log since the last start's === line.
this_start() { tac "$1" | sed '/^=== /q' | tac; }

# Waits for the ready text (or half a second alive); on an early exit shows the log's tail.
svc_wait_ready() {
  local name="$1" pid="$2" log="$3" text="${READY_TEXT[$1]:-}" i
  for i in $(seq 100); do
    if ((pid <= 0)) || ! kill -0 "$pid" 2>/dev/null; then
      say "$name exited at once; the end of $log:" >&2
      this_start "$log" | tail -n 15 | sed 's/^/  | /' >&2
      rm -f "$RUN_DIR/$name.pid" "$RUN_DIR/$name.since"
      return 1
    fi
    if [[ -n "$text" ]]; then
      this_start "$log" | grep -q -- "$text" && return 0
    elif ((i >= 5)); then
      return 0
    fi
    sleep 0.1
  done
  [[ -z "$text" ]] || say "$name: no '$text' in its log after 10 s; going on" >&2
}

# svc_stop NAME: SIGTERM, STOP_DEADLINE seconds, then SIGKILL. Says how it ended.
svc_stop() {
  local name="$1" pid i
  pid="$(svc_pid "$name")"
  if [[ -z "$pid" ]]; then
    say "$name is not running"
    return 0
  fi
  kill -TERM "$pid" 2>/dev/null || true
  for i in $(seq $((STOP_DEADLINE * 10))); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then
    kill -KILL "$pid" 2>/dev/null || true
    say "stopped $name (pid $pid): SIGKILL after ${STOP_DEADLINE} s without exiting on SIGTERM"
  else
    say "stopped $name (pid $pid)"
  fi
  if svc_is_tty "$name"; then tmux_cmd kill-session -t "$name" 2>/dev/null || true; fi
  rm -f "$RUN_DIR/$name.pid" "$RUN_DIR/$name.since"
  return 0
}

# The flags NAME was last started with (into SVC_ARGS); false when it never was.
svc_last_args() {
  SVC_ARGS=()
  [[ -f "$RUN_DIR/$1.args" ]] || return 1
  eval "SVC_ARGS=($(cat "$RUN_DIR/$1.args"))"
}

# Every service this run folder knows of: the mesh's, then any started by hand.
svc_known() {
  local names=" $MESH_SERVICES " f n
  for f in "$RUN_DIR"/*.args; do
    [[ -e "$f" ]] || continue
    n="$(basename "$f" .args)"
    [[ "$names" == *" $n "* ]] || names+="$n "
  done
  echo "$names"
}

# Stop order: whatever can move the robot first (the controller, then the bridge, which stop
# it on the way out), then the rest, last started first.
svc_stop_order() {
  local all=("$@") out=() n i
  for n in fuzzy-controller sip-bridge; do
    [[ " ${all[*]} " == *" $n "* ]] && out+=("$n")
  done
  for ((i = ${#all[@]} - 1; i >= 0; i--)); do
    n="${all[i]}"
    [[ "$n" == fuzzy-controller || "$n" == sip-bridge ]] || out+=("$n")
  done
  echo "${out[@]}"
}
