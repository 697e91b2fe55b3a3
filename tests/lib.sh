# lib.sh: TAP helpers for the shell tests (sourced).  The plan is printed
# at the end, so a test file can count as it goes.
: "${top_builddir:=.}" "${top_srcdir:=.}"
BIN="$top_builddir/bin"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/aj-test.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
tap_n=0
tap_failed=0

ok () {   # ok STATUS DESCRIPTION: STATUS 0 passes
  tap_n=$((tap_n + 1))
  if [ "$1" -eq 0 ]; then echo "ok $tap_n - $2"; else echo "not ok $tap_n - $2"; tap_failed=1; fi
}
skip () {  # skip DESCRIPTION REASON
  tap_n=$((tap_n + 1))
  echo "ok $tap_n - $1 # SKIP $2"
}
diag () { echo "# $*"; }
done_testing () { echo "1..$tap_n"; exit 0; }

# run TOOL ARGS...: sets $status, output in $TMP/out and $TMP/err.
run () {
  tool=$1; shift
  "$BIN/$tool" "$@" > "$TMP/out" 2> "$TMP/err" < /dev/null
  status=$?
}

# close A B TOL: |A - B| <= TOL * max(1, |B|)
close () {
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN {
    d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; if (m < 1) m = 1;
    exit !(a == a + 0 && d <= t * m) }'
}

# key FILE NAME: the value of a "key value" line
key () { awk -v k="$2" '$1 == k { print $2; exit }' "$1"; }

# A command started with & by a script has SIGINT ignored (POSIX), and the
# tools keep an ignored signal ignored: $UNIGNORE restores the default so
# that a test can interrupt a background run with SIGINT (coreutils >= 9.1).
UNIGNORE=
if env --default-signal=INT true 2> /dev/null; then UNIGNORE="env --default-signal=INT"; fi
