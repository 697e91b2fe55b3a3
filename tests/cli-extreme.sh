# cli-extreme.sh: extreme but valid parameters never hang a tool or print a
# wrong-looking number: each run ends within a generous bound (a hang
# guard, not a benchmark) with exit 0 and finite numbers, NaN only where the
# interface documents it (no resonance; a failed point's row, reported on
# stderr), or exit 1 with a message.  The stiff corner works with an
# implicit stepper, agrees with the explicit one, and the tools say when
# the explicit stepper is the wrong choice.
. "$top_srcdir/tests/lib.sh"
BOUND=${AJ_EXTREME_BOUND:-180}   # seconds per run

# finite_kv FILE ALLOWED: every "key value" has a finite value, except the
# keys in ALLOWED, which may be nan
finite_kv () {
  awk -v allowed=" $2 " '/^#/ || NF < 2 { next }
    ($2 == "nan" || $2 == "-nan") && index(allowed, " " $1 " ") == 0 { bad = 1 }
    $2 ~ /inf/ { bad = 1 }
    END { exit bad }' "$1"
}
# finite_rows FILE FIRST LAST: columns FIRST..LAST are finite on every row,
# or the row is a failed point (its column 2 is nan)
finite_rows () {
  awk -v a="$2" -v b="$3" '/^#/ || NF == 0 { next }
    { if ($2 == "nan") { failed++; next }
      for (i = a; i <= b; i++) if ($i == "nan" || $i ~ /inf/) bad = 1 }
    END { exit bad }' "$1"
}

# timed TOOL ARGS...: run under the bound; sets $status (124: it hung)
timed () {
  tool=$1; shift
  timeout "$BOUND" "$BIN/$tool" "$@" > "$TMP/out" 2> "$TMP/err" < /dev/null
  status=$?
}

check () {   # check DESCRIPTION: a run ended well
  if [ $status = 0 ]; then
    case $tool in
      aj-linear) finite_kv "$TMP/out" "bandwidth resonance_freq resonance_peak resonance_peak_deg rho_db peak_time" \
                 && { [ "$(key "$TMP/out" rho_db)" != nan ] || [ "$(key "$TMP/out" p_rigid_deg)" = 0 ]; } \
                 && { [ "$(key "$TMP/out" peak_time)" != nan ] \
                      || awk -v z="$(key "$TMP/out" zeta)" 'BEGIN { exit !(z >= 1) }'; } ;;
      aj-relax) finite_kv "$TMP/out" "" ;;
      aj-sweep) finite_rows "$TMP/out" 2 12 \
                && { ! grep -v '^#' "$TMP/out" | awk '$2 == "nan"' | grep -q . || grep -q ': f = ' "$TMP/err"; } ;;
      aj-sim) finite_rows "$TMP/out" 1 5 ;;
      aj-bode) awk '/^#/ { next }   # -inf dB only for a zero gain, nan rho only for P_rigid 0
                    { for (i = 1; i <= 7; i++) if ($i == "nan" || $i ~ /inf/) {
                        if (i == 3 && $3 == "-inf" && $2 == 0) continue
                        if (i == 5 && $5 == "nan" && $7 == 0) continue
                        bad = 1 } }
                    END { exit bad }' "$TMP/out" ;;
    esac
    ok $? "$1: exit 0, finite numbers"
  else
    [ $status = 1 ] && [ -s "$TMP/err" ] && [ ! -s "$TMP/out" ]
    ok $? "$1: exit $status ($(head -n 1 "$TMP/err"))"
  fi
}

for ex in "--eta-p 1e6" "--inertia 1e-6" "--eta-a 1e7" "--freq 1e4" "--mu-m 1e-4" "--mu-m 1e4" \
          "--geometry printed" "--gating activation" "--geometry printed --gravity printed --mu-m 10" \
          "--gating activation --mu-m 1e-4 --eta-p 1e6"; do
  timed aj-linear $ex; check "aj-linear $ex"
  timed aj-sim $ex --periods 2 --samples-per-period 50; check "aj-sim $ex"
  # aj-bode and aj-sweep sweep the frequency, aj-relax has no drive: no --freq
  case $ex in --freq*) continue;; esac
  timed aj-bode $ex --points 30; check "aj-bode $ex"
  timed aj-relax $ex; check "aj-relax $ex"
  timed aj-sweep $ex --points 3 --fmin 0.1 --fmax 10 --accuracy 1e-3; check "aj-sweep $ex"
done
timed aj-bode --points 2 --fmin 1e3 --fmax 1e4; check "aj-bode at f = 1e3, 1e4"
# the drive frequency at its extreme, through the sweep itself
timed aj-sweep --points 2 --fmin 1e3 --fmax 1e4; check "aj-sweep at f = 1e3, 1e4"

# The stiff corner (J = 1e-6, eta_a = 1e7): the explicit stepper is warned
# about; the implicit ones, and auto (which picks bsimp there), give the
# same steady state.
STIFF="--inertia 1e-6 --eta-a 1e7 --points 1 --fmin 1"
timed aj-sweep $STIFF --stepper rk8pd
check "aj-sweep stiff corner, rk8pd"
grep -q 'warning: the joint is stiff.*--stepper bsimp' "$TMP/err"
ok $? "the explicit stepper on the stiff corner is warned about"
ref=$(grep -v '^#' "$TMP/out")
for st in auto bsimp rk4imp msbdf; do
  timed aj-sweep $STIFF --stepper $st
  check "aj-sweep stiff corner, $st"
  ! grep -q warning "$TMP/err"
  ok $? "no warning with $st"
  got=$(grep -v '^#' "$TMP/out")
  # p2p, ext, fl, amp1 within 1e-3 deg; phase1 within 1e-3 deg
  echo "$ref | $got" | awk -F'|' '{ split($1, a, " "); split($2, b, " ");
    for (i = 2; i <= 7; i++) { if (i == 3) continue; d = a[i] - b[i]; if (d < 0) d = -d; if (d > 1e-3) bad = 1 }
    exit bad }'
  ok $? "$st agrees with rk8pd on p2p, ext, fl, amp1, phase1 to 1e-3 deg"
done
timed aj-sweep --points 1 --fmin 1
! grep -q warning "$TMP/err"
ok $? "no stiffness warning at the defaults"
done_testing
