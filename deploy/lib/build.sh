# shellcheck shell=bash
# build and test: install the Debian packages, configure and build incrementally, run ctest.
# Only in a source tree; an installed tree has nothing to build.

install_and_build() {
  local sanitize="${1:-}"
  [[ "$PMESH_TREE" == source ]] || die "build/test need the source tree; this is an installed tree ($ROOT)"
  "$ROOT/deploy/install-deps.sh"
  local generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  local extra=()
  if [[ "$sanitize" == "sanitize" ]]; then
    BUILD_DIR="$ROOT/build-asan"
    BIN="$BUILD_DIR/bin"
    extra=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DPMESH_SANITIZE=address,undefined")
  fi
  if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
    say "configuring $BUILD_DIR"
    cmake -S "$ROOT" -B "$BUILD_DIR" "${generator[@]}" "${extra[@]}"
  fi
  say "building ($JOBS jobs)"
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

cmd_test() {
  local sanitize=""
  if [[ "${1:-}" == "--sanitize" ]]; then sanitize=sanitize; shift; fi
  install_and_build "$sanitize"
  local env=()
  # ASan's leak checker would report Cyclone's process-lifetime allocations; leaks are checked
  # under valgrind by their own test instead.
  [[ -n "$sanitize" ]] && env=(ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1)
  say "running tests"
  env "${env[@]}" ctest --test-dir "$BUILD_DIR" -j2 --output-on-failure "$@"
}
