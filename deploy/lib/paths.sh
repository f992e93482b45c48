# shellcheck shell=bash
# Where the launcher finds its programs and data, in a source+build tree or an installed tree.
#
#   source tree:    deploy/pioneer-mesh, programs in $PMESH_BUILD_DIR/bin (default build/bin),
#                   data next to the code that owns it (sim_ode/worlds, deploy/profiles, ...).
#   installed tree: <prefix>/bin/pioneer-mesh (or <prefix>/libexec/...), programs in
#                   <prefix>/bin, data in <prefix>/share/pioneer-mesh/{worlds,rules,cyclonedds,
#                   profiles,systemd}, this library in <prefix>/share/pioneer-mesh/lib.
# Sets: PMESH_TREE (source|installed), ROOT, BUILD_DIR, BIN, WORLDS_DIR, RULES_DIR, CDDS_DIR,
# PROFILES_DIR, SYSTEMD_DIR, RUN_DIR_DEFAULT.

# pmesh_locate SELF_DIR: SELF_DIR is the launcher's own directory, symlinks resolved.
pmesh_locate() {
  local self_dir="$1"
  if [[ -f "$self_dir/../CMakeLists.txt" && -d "$self_dir/profiles" ]]; then
    PMESH_TREE=source
    ROOT="$(cd "$self_dir/.." && pwd)"
    BUILD_DIR="${PMESH_BUILD_DIR:-$ROOT/build}"
    BIN="${PMESH_BIN_DIR:-$BUILD_DIR/bin}"
    WORLDS_DIR="$ROOT/sim_ode/worlds"
    RULES_DIR="$ROOT/services/fuzzy_controller/rules"
    CDDS_DIR="$ROOT/deploy/cyclonedds"
    PROFILES_DIR="$ROOT/deploy/profiles"
    SYSTEMD_DIR="$ROOT/deploy/systemd"
    RUN_DIR_DEFAULT="$BUILD_DIR/run"
  else
    PMESH_TREE=installed
    ROOT="$(cd "$self_dir/.." && pwd)"  # the prefix
    BUILD_DIR=""
    BIN="${PMESH_BIN_DIR:-$ROOT/bin}"
    local share="$ROOT/share/pioneer-mesh"
    WORLDS_DIR="$share/worlds"
    RULES_DIR="$share/rules"
    CDDS_DIR="$share/cyclonedds"
    PROFILES_DIR="$share/profiles"
    SYSTEMD_DIR="$share/systemd"
    RUN_DIR_DEFAULT="${XDG_RUNTIME_DIR:-/tmp}/pioneer-mesh-$(id -u)"
    if [[ -n "${XDG_RUNTIME_DIR:-}" ]]; then RUN_DIR_DEFAULT="$XDG_RUNTIME_DIR/pioneer-mesh"; fi
  fi
}


# Path of a program; fails with a message naming where it looked.
pmesh_program() {
  local name="$1"
  [[ -x "$BIN/$name" ]] || die "$name not found in $BIN$([[ $PMESH_TREE == source ]] && echo ' (not built yet? run: deploy/pioneer-mesh build)')"
  echo "$BIN/$name"
}

# True when the program exists and its --help mentions FLAG (how profiles ask "does the
# simulator have a camera?").
declare -A HELP_TEXT=()
pmesh_program_has_flag() {
  local name="$1" flag="$2"
  [[ -x "$BIN/$name" ]] || return 1
  [[ -v "HELP_TEXT[$name]" ]] || HELP_TEXT[$name]="$("$BIN/$name" --help 2>/dev/null || true)"
  [[ "${HELP_TEXT[$name]}" == *"$flag"* ]]
}
