# lib.sh — shared by the shell tests: paths, a scratch folder, and pass/fail bookkeeping.
set -u
: "${PENUMBRA:?}" "${top_srcdir:?}"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/penumbra-test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
failures=0
checks=0
ok() { checks=$((checks + 1)); echo "ok - $*"; }
not_ok() { checks=$((checks + 1)); failures=$((failures + 1)); echo "not ok - $*"; }
# expect CONDITION-COMMAND... ; name in $what
check() { what=$1; shift; if "$@"; then ok "$what"; else not_ok "$what"; fi; }
# POVRAY: the configured povray, else the one on PATH, else empty.
find_povray() {
  if [ -z "${POVRAY:-}" ] || ! command -v "$POVRAY" >/dev/null 2>&1; then
    POVRAY=$(command -v povray || true)
  fi
}
# Exit 77 (skipped) with a message when POV-Ray is not installed; $1 says what is skipped.
require_povray() {
  find_povray
  if [ -z "$POVRAY" ]; then
    echo "POV-Ray is not installed (Debian package povray): $1 skipped"
    exit 77
  fi
}
finish() {
  echo "$checks checks, $failures failed"
  [ "$failures" -eq 0 ] && exit 0
  exit 1
}
