# shellcheck shell=bash
# install-systemd: writes the systemd units of one side of the mesh (the onboard computer by
# default) from a profile: the pioneer-mesh@.service template, pioneer-mesh.target wanting one
# instance per service of the profile, ordering drop-ins (the controller stops before the bridge,
# the bridge waits for the serial device), and the settings files the units read. Everything
# goes under DESTDIR (default /), so a package build or a test can write it anywhere.

cmd_install_systemd() {
  local profile=onboard destdir="${DESTDIR:-}" bindir="$BIN" unitdir=/etc/systemd/system sysconfdir=/etc
  VAR_OVERRIDE=()
  mesh_load
  while [[ $# -gt 0 ]]; do
    case "$1" in
      --destdir) destdir="$2"; shift 2 ;;
      --prefix) bindir="$2/bin"; shift 2 ;;
      --bindir) bindir="$2"; shift 2 ;;
      --unitdir) unitdir="$2"; shift 2 ;;
      --sysconfdir) sysconfdir="$2"; shift 2 ;;
      --domain) MESH_DOMAIN="$2"; shift 2 ;;
      --robot) MESH_ROBOT="$2"; shift 2 ;;
      --set) VAR_OVERRIDE[${2%%=*}]="${2#*=}"; shift 2 ;;
      -*) die "install-systemd: unknown option '$1'" ;;
      *) profile="$1"; shift ;;
    esac
  done
  [[ -f "$SYSTEMD_DIR/pioneer-mesh@.service.in" ]] || die "install-systemd: no unit templates in $SYSTEMD_DIR"
  RUN_DIR=/run/pioneer-mesh  # {run} in a unit's flags
  profile_load "$(profile_path "$profile")"
  local s
  for s in "${PROFILE_SKIPPED[@]}"; do say "skipping $s"; done
  local units="$destdir$unitdir" conf="$destdir$sysconfdir/pioneer-mesh"
  mkdir -p "$units" "$conf"
  local subst=(-e "s|@BINDIR@|$bindir|g" -e "s|@SYSCONFDIR@|$sysconfdir|g" -e "s|@PROFILE@|$profile|g")
  sed "${subst[@]}" "$SYSTEMD_DIR/pioneer-mesh@.service.in" >"$units/pioneer-mesh@.service"
  local wants="" name
  for name in "${PROFILE_SERVICES[@]}"; do wants+="pioneer-mesh@$name.service "; done
  sed "${subst[@]}" -e "s|@WANTS@|${wants% }|" "$SYSTEMD_DIR/pioneer-mesh.target.in" >"$units/pioneer-mesh.target"

  # The Cyclone profile is a file people edit (interface, peers): copied once, never overwritten.
  local cdds="${PMESH_CDDS_CONFIG:-$PROFILE_CDDS}" cdds_conf=""
  if [[ -n "$cdds" ]]; then
    cdds_conf="$sysconfdir/pioneer-mesh/cyclonedds.xml"
    if [[ -f "$destdir$cdds_conf" ]]; then say "keeping the existing $destdir$cdds_conf"
    else cp "$cdds" "$destdir$cdds_conf"; fi
  fi
  {
    echo "# pioneer-mesh: the settings every service of this host reads (profile $profile)."
    echo "PMESH_DOMAIN=$MESH_DOMAIN"
    echo "PMESH_ROBOT=$MESH_ROBOT"
    [[ -n "$cdds_conf" ]] && echo "PMESH_CDDS_CONFIG=$cdds_conf"
    # The programs read their DDS Security set from here (each its own identity in it).
    [[ -n "${PMESH_SECURITY_DIR:-}" ]] && echo "PMESH_SECURITY_DIR=$PMESH_SECURITY_DIR"
  } >"$conf/mesh.conf"
  for name in "${PROFILE_SERVICES[@]}"; do
    printf '# Flags of %s (from the %s profile).\nPMESH_ARGS=%s\n' "$name" "$profile" "${PROFILE_ARGS[$name]}" >"$conf/$name.conf"
    local dropin="$units/pioneer-mesh@$name.service.d"
    rm -rf "$dropin"
    if [[ "$name" == sip-bridge && "${PROFILE_ARGS[$name]}" =~ --serial[[:space:]]+([^[:space:]]+) ]]; then
      local dev="${BASH_REMATCH[1]}"
      mkdir -p "$dropin"
      printf '# The robot is on %s: start once the device is there.\n[Unit]\nAfter=%s\nWants=%s\n' \
        "$dev" "$(systemd-escape --path --suffix=device "$dev")" "$(systemd-escape --path --suffix=device "$dev")" >"$dropin/serial.conf"
    fi
    if [[ "$name" == fuzzy-controller && " ${PROFILE_SERVICES[*]} " == *" sip-bridge "* ]]; then
      # Stop order is the reverse of start order: the controller (which zeroes the wheels)
      # stops before the bridge does.
      mkdir -p "$dropin"
      printf '[Unit]\nAfter=pioneer-mesh@sip-bridge.service\n' >"$dropin/order.conf"
    fi
  done
  say "wrote the units to $units and the settings to $conf (services: ${PROFILE_SERVICES[*]})"
  say "then: systemctl daemon-reload && systemctl enable --now pioneer-mesh.target"
}
