# shellcheck shell=bash
# Profiles: small text files naming the services of one side of the mesh and their flags.
# The grammar (one statement a line, # starts a comment, words split on blanks, no quoting):
#
#   cyclonedds FILE|builtin         the Cyclone DDS profile (builtin: the compiled-in loopback)
#   set NAME [VALUE]                a default for {NAME} (empty without VALUE); `--set NAME=VALUE` wins
#   service NAME FLAGS...           run program NAME with FLAGS (after the common flags)
#   prepare NAME FLAGS...           run program NAME with FLAGS once, to its end, before the
#                                   services start (e.g. the simulator writing its camera's
#                                   calibration for stereo-depth); `up` fails when it fails
#   when PROG:FLAG service ...      only when `PROG --help` lists FLAG (also: when ... prepare)
#   unless PROG:FLAG service ...    only when it does not
#   when exists:PATH service ...    only when PATH exists (unless: when it does not)
#
# {NAME} in a value is replaced by a `set` value or a built-in: {worlds} {rules} {cyclonedds}
# {profiles} {run} {domain} {robot}. {port} is special: the ARCOS TCP port, checked free at
# `up` (the next free one is taken, and said so, unless it was set on the command line).

# Inputs: PROFILE_FILE; VAR_OVERRIDE (assoc, from --set). Outputs: PROFILE_SERVICES (start
# order), PROFILE_ARGS (assoc NAME -> flags, one string), PROFILE_CDDS, VARS (assoc).
declare -A VAR_OVERRIDE=() VARS=() PROFILE_ARGS=()
PROFILE_SERVICES=() PROFILE_CDDS="" PROFILE_SKIPPED=() PROFILE_PREPARE=()

profile_names() {
  local f
  for f in "$PROFILES_DIR"/*.profile; do [[ -e "$f" ]] && printf '%s ' "$(basename "$f" .profile)"; done
}

profile_path() {
  local p="$1"
  if [[ -f "$p" ]]; then echo "$p"
  elif [[ -f "$PROFILES_DIR/$p.profile" ]]; then echo "$PROFILES_DIR/$p.profile"
  else die "no profile '$p' (the profiles: $(profile_names))"
  fi
}

expand_vars() {  # expand_vars TEXT: replaces every {NAME}; an unknown name is an error
  local text="$1" name
  while [[ "$text" =~ \{([a-z_]+)\} ]]; do
    name="${BASH_REMATCH[1]}"
    [[ -v "VARS[$name]" ]] || die "$PROFILE_FILE: {$name} is not set (add 'set $name VALUE' or --set $name=VALUE)"
    text="${text//\{$name\}/${VARS[$name]}}"
  done
  echo "$text"
}

profile_load() {
  PROFILE_FILE="$1"
  VARS=([worlds]="$WORLDS_DIR" [rules]="$RULES_DIR" [cyclonedds]="$CDDS_DIR" [profiles]="$PROFILES_DIR"
    [run]="$RUN_DIR" [domain]="$MESH_DOMAIN" [robot]="$MESH_ROBOT")
  PROFILE_SERVICES=() PROFILE_ARGS=() PROFILE_CDDS="" PROFILE_SKIPPED=() PROFILE_PREPARE=()
  local line n=0 words cond
  # First pass: the set statements, so that order does not matter.
  while IFS= read -r line || [[ -n "$line" ]]; do
    line="${line%%#*}"
    read -ra words <<<"$line"
    [[ "${words[0]:-}" == set ]] || continue
    [[ ${#words[@]} -ge 2 ]] || die "$PROFILE_FILE: 'set' needs a name: $line"
    VARS[${words[1]}]="${words[*]:2}"
  done <"$PROFILE_FILE"
  local k
  for k in "${!VAR_OVERRIDE[@]}"; do VARS[$k]="${VAR_OVERRIDE[$k]}"; done
  while IFS= read -r line || [[ -n "$line" ]]; do
    n=$((n + 1))
    line="${line%%#*}"
    read -ra words <<<"$line"
    [[ ${#words[@]} -eq 0 ]] && continue
    cond=""
    case "${words[0]}" in
      set) continue ;;
      cyclonedds)
        [[ ${#words[@]} -eq 2 ]] || die "$PROFILE_FILE:$n: 'cyclonedds' takes one file or 'builtin'"
        PROFILE_CDDS="$(expand_vars "${words[1]}")"
        [[ "$PROFILE_CDDS" == builtin ]] && PROFILE_CDDS=""
        [[ -z "$PROFILE_CDDS" || -f "$PROFILE_CDDS" ]] || die "$PROFILE_FILE:$n: no Cyclone profile $PROFILE_CDDS"
        continue ;;
      when | unless)
        [[ "${words[1]:-}" == ?*:?* && ("${words[2]:-}" == service || "${words[2]:-}" == prepare) ]] ||
          die "$PROFILE_FILE:$n: expected '${words[0]} PROGRAM:FLAG|exists:PATH service|prepare NAME ...'"
        cond="${words[0]} ${words[1]}"
        words=("${words[@]:2}") ;;
    esac
    [[ ("${words[0]}" == service || "${words[0]}" == prepare) && -n "${words[1]:-}" ]] ||
      die "$PROFILE_FILE:$n: unknown statement '${words[0]}' (cyclonedds, set, service, prepare, when, unless)"
    local name="${words[1]}"
    if [[ -n "$cond" ]]; then
      local kind="${cond%% *}" what="${cond#* }" has=no why
      if [[ "$what" == exists:* ]]; then
        what="$(expand_vars "${what#exists:}")"
        [[ -e "$what" ]] && has=yes
        why="there is no $what"
      else
        pmesh_program_has_flag "${what%%:*}" "${what#*:}" && has=yes
        why="${what%%:*} --help does not list ${what#*:}"
      fi
      if [[ ($kind == when && $has == no) || ($kind == unless && $has == yes) ]]; then
        [[ $kind == when ]] && PROFILE_SKIPPED+=("$name: $why")
        continue
      fi
    fi
    if [[ "${words[0]}" == prepare ]]; then
      PROFILE_PREPARE+=("$name $(expand_vars "${words[*]:2}")")
      continue
    fi
    [[ -v "PROFILE_ARGS[$name]" ]] && die "$PROFILE_FILE:$n: $name is named twice"
    PROFILE_SERVICES+=("$name")
    PROFILE_ARGS[$name]="$(expand_vars "${words[*]:2}")"
  done <"$PROFILE_FILE"
  # A skip is worth saying only when the service is not in the profile another way.
  local s kept=()
  for s in "${PROFILE_SKIPPED[@]}"; do [[ -v "PROFILE_ARGS[${s%%:*}]" ]] || kept+=("$s"); done
  PROFILE_SKIPPED=("${kept[@]}")
}
