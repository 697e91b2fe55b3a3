# peer-auto.sh: the AUTO-07p peer check (examples/peer/auto).  Skipped,
# as a whole, when AUTO-07p (its Python interface, gfortran to build the
# problem) is not installed.  Checks that the AUTO problem's right-hand
# side is the toolkit's (aj-sim's time series to 1e-8 deg); runs the
# driver; checks the events it finds (one fold, one branch point, the
# pair of period doublings of the asymmetric orbits, and the pair on the
# period-2 branches born there) against direct integration of the same
# right-hand side across each of them; checks AUTO's stable orbits and
# Floquet multipliers against aj-sweep's shooting; and, once aj-sweep has
# --continue, its events against AUTO's.
. "$top_srcdir/tests/lib.sh"

AUTO_DIR=${AUTO_DIR:-/usr/lib/auto-07p}
PEER="$top_srcdir/examples/peer/auto"
# the C interface's header: under AUTO_DIR from a source build, in
# /usr/include from Debian's package
AUTO_INC=$AUTO_DIR/include
[ -f "$AUTO_INC/auto_f2c.h" ] || AUTO_INC=/usr/include
if ! command -v python3 > /dev/null || ! command -v gfortran > /dev/null \
   || [ ! -f "$AUTO_DIR/python/auto/__init__.py" ] || [ ! -f "$AUTO_INC/auto_f2c.h" ]; then
  # A TAP plan of 0 with SKIP: the harness reports the file as skipped
  # (tap-driver.sh takes a nonzero exit, 77 included, as an error).
  echo "1..0 # SKIP AUTO-07p (auto-07p, with python3 and gfortran) is not installed"
  exit 0
fi
DEG=57.29577951308232

# --- The right-hand side: joint.c's func (oscillator included) by RK4
# against aj-sim at rtol 1e-13.  Measured: RK4 at 200 steps per sample
# (20000 per period) is within 4e-11 deg of itself at 800 steps, and
# aj-sim prints 12 significant digits (theta_deg < 400: rounding 5e-10 deg;
# omega_deg < 2e4: 1e-8); observed differences 5e-10 deg and 1.2e-8 deg
# per unit time.  A relative change of 1e-6 in any parameter moves theta by
# more than 1e-5 deg here.
${CC:-cc} -std=c11 -O2 -I"$AUTO_INC" -o "$TMP/joint-ode" "$PEER/joint-ode.c" -lm
ok $? "joint-ode.c (joint.c's right-hand side) compiles"
for set in "1 90" "15 90" "40 90" "15 200"; do
  set -- $set
  "$TMP/joint-ode" series "$1" 3 100 200 "$2" > "$TMP/rk.txt"
  "$BIN/aj-sim" --freq "$1" --theta0 "$2" --spin-limit inf --periods 3 --samples-per-period 100 \
    --rtol 1e-13 --atol 1e-16 --quiet | grep -v '^#' > "$TMP/sim.txt"
  paste "$TMP/rk.txt" "$TMP/sim.txt" | awk '
    { n++; d = $2 - $5; e = $3 - $6; if (d < 0) d = -d; if (e < 0) e = -e
      t = $1 - $4; if (t < 0) t = -t; if (t > 1e-9) bad = 1
      if (d > md) md = d; if (e > me) me = e }
    END { printf "# max |dtheta| %.3g deg, |domega| %.3g deg/t over %d samples\n", md, me, n
          exit !(n == 301 && !bad && md <= 1e-8 && me <= 1e-7) }'
  ok $? "AUTO right-hand side = aj-sim's at f = $1 from theta0 = $2 deg (theta to 1e-8 deg)"
done

# --- The continuation, the period-2 branches from the first period
# doublings included (about 30 s of CPU).
python3 "$PEER/run.py" "$TMP/auto" --period-doubled > "$TMP/peer.txt" 2> "$TMP/peer.err"
ok $? "run.py runs AUTO-07p"
sed 's/^/# /' "$TMP/peer.txt" | grep -v '^# uz\|^# segment'
[ -s "$TMP/auto/branches.txt" ]
ok $? "run.py writes the branches' points"

# field VALUE...: the lines of peer.txt that start with the words given
lines () { awk -v k="$*" 'index($0, k " ") == 1' "$TMP/peer.txt"; }
count () { lines "$@" | wc -l | tr -d ' '; }

# Events: one fold (of the lower branch), one branch point (of the upper
# branch, on the symmetric orbit: bias 0), a period doubling on each
# asymmetric branch at the same f with opposite biases, and one on each
# period-2 branch from them, no torus; in order f_PD < f_BP < f_LP.
[ "$(count event LP)" = 1 ] && [ "$(count event BP)" = 1 ] && [ "$(count event PD)" = 4 ] \
  && [ "$(count event NS)" = 0 ] && [ "$(count event)" = 6 ]
ok $? "events: 1 LP, 1 BP, 4 PD, no NS"
LP=$(lines event LP | awk '{print $3}'); LP_P2P=$(lines event LP | awk '{print $4}')
BP=$(lines event BP | awk '{print $3}')
PD=$(lines event PD | awk 'NR == 1 {print $3}')
lines event LP | awk '{exit !($6 == "lower")}' && lines event BP | awk '{exit !($6 == "upper")}'
ok $? "the fold is on the lower branch, the branch point on the upper one"
# the BP's bias: AUTO locates it to a few 1e-6 deg off the symmetric orbit
lines event BP | awk '{exit !($5 < 1e-4 && $5 > -1e-4)}'
ok $? "the branch point is on the symmetric orbit (|bias| < 1e-4 deg)"
# the mirrored pair: the same event to AUTO's location tolerance
lines event PD | awk 'NR == 1 {f = $3; p = $4; b = $5}
  NR == 2 {d = f - $3; q = p - $4; s = b + $5
           exit !(d < 1e-6 && d > -1e-6 && q < 1e-4 && q > -1e-4 && s < 1e-4 && s > -1e-4 && b * $5 < 0)}'
ok $? "the two period doublings are mirror images (f to 1e-6, p2p and -bias to 1e-4 deg)"
# the period-2 branches' doublings: on them (NR 3, 4), a mirror pair too,
# below the first
PD2=$(lines event PD | awk 'NR == 3 {print $3}')
lines event PD | awk -v f1="$PD" 'NR == 3 {f = $3; p = $4; b = $5; ok3 = $6 ~ /-pd1$/}
  NR == 4 {d = f - $3; q = p - $4; s = b + $5
           exit !(ok3 && $6 ~ /-pd1$/ && d < 1e-6 && d > -1e-6 && q < 1e-4 && q > -1e-4 \
                  && s < 1e-4 && s > -1e-4 && b * $5 < 0 && f < f1)}'
ok $? "the period-2 branches' period doublings: a mirror pair below the first ($PD2)"
awk -v a="$PD" -v b="$BP" -v c="$LP" 'BEGIN {exit !(a < b && b < c && a >= 1 && c <= 40)}'
ok $? "1 <= f_PD ($PD) < f_BP ($BP) < f_LP ($LP) <= 40"

# start TYPE: theta_deg omega_deg of the event's orbit at the drive's phase 0
start () { lines start "$1" | awk 'NR == 1 {print $4, $5}'; }
# orbit F THETA OMEGA: joint-ode's steady state from there, 2000 periods
# (the slowest multiplier, near a bifurcation, is at most 0.98 at the
# frequencies below: 0.98^2000 < 1e-17) at 2000 samples per period; prints
# p2p_deg bias_deg moved: p2p with each extremum refined by the parabola
# through its sample and the two beside it (error O(dt^3)); moved, the
# change of x over the last period, rad (a period-1 orbit: < 1e-8).
orbit () {
  "$TMP/joint-ode" orbit "$1" 2000 2000 1 "$2" "$3" > "$TMP/orbit.dat" 2> "$TMP/orbit.err"
  awk -v deg=$DEG -v moved="$(awk '{print $7}' "$TMP/orbit.err")" '
    { n++; y[n] = $2; if (n > 1) s += $2 }
    function peak(i, sg,   a, b, c) {
      a = sg * y[i == 1 ? n - 1 : i - 1]; b = sg * y[i]; c = sg * y[i == n ? 2 : i + 1]
      return sg * (b + (c - a) * (c - a) / (8 * (2 * b - a - c)))
    }
    END { hi = lo = 1; for (i = 1; i < n; i++) { if (y[i] > y[hi]) hi = i; if (y[i] < y[lo]) lo = i }
          printf "%.10g %.10g %s\n", (peak(hi, 1) - peak(lo, -1)) * deg, s / (n - 1) * deg, moved }' \
    "$TMP/orbit.dat"
}
# uz BRANCH F: f p2p_deg bias_deg stable floquet of AUTO's labelled point
uz () { lines uz "$1" | awk -v f="$2" '$3 - f < 1e-6 && f - $3 < 1e-6 {print $3, $4, $5, $6, $7; exit}'; }

# The fold, by integration of the same right-hand side from the fold's
# orbit: at f = 16.07, just below it, the orbit stays on the lower branch
# (AUTO's point there: p2p and bias to 1e-5 deg, the sampling and RK4
# error being below 1e-6 deg; AUTO's collocation error at NTST = 100 is
# below 3e-6 deg, the change to NTST = 200); at f_LP + 0.02 there is no
# orbit near it and the joint goes to another (p2p more than 1 deg away).
set -- $(uz lower 16.07)
F=$1 AP2P=$2 ABIAS=$3 ASTAB=$4
set -- $(orbit "$F" $(start LP))
diag "f $F: AUTO p2p $AP2P bias $ABIAS stable $ASTAB; integration p2p $1 bias $2 moved $3"
[ "$ASTAB" = 1 ] && awk -v p="$1" -v q="$AP2P" -v a="$2" -v b="$ABIAS" -v m="$3" \
  'BEGIN {exit !(p - q < 1e-5 && q - p < 1e-5 && a - b < 1e-5 && b - a < 1e-5 && m < 1e-8)}'
ok $? "below the fold (f = 16.07): integration stays on AUTO's stable lower orbit (1e-5 deg)"
F=$(awk -v f="$LP" 'BEGIN {printf "%.8f", f + 0.02}')
set -- $(orbit "$F" $(start LP))
diag "f $F: integration from the fold's orbit: p2p $1 bias $2 (fold p2p $LP_P2P)"
awk -v a="$1" -v b="$LP_P2P" 'BEGIN {d = a - b; exit !(d > 1 || d < -1)}'
ok $? "past the fold (f_LP + 0.02): the joint leaves the lower branch"

# The branch point and the period doubling, from the PD orbit: at f_BP +
# 0.02 the joint goes to the symmetric upper orbit (bias 0); at f = 13.85,
# between them, to one of AUTO's stable asymmetric orbits (p2p and |bias|
# to 1e-5 deg), with the symmetric one unstable there; at f_PD - 0.02 to
# no period-1 orbit (the last period moves x by more than 1e-4 rad).
F=$(awk -v f="$BP" 'BEGIN {printf "%.8f", f + 0.02}')
set -- $(orbit "$F" $(start PD))
diag "f $F: integration from the PD orbit: p2p $1 bias $2 moved $3"
awk -v b="$2" -v m="$3" 'BEGIN {exit !(b < 1e-6 && b > -1e-6 && m < 1e-8)}'
ok $? "above the branch point (f_BP + 0.02): the symmetric orbit (|bias| < 1e-6 deg)"
set -- $(uz upper-bp1+ 13.85)
F=$1 AP2P=$2 ABIAS=$3 ASTAB=$4
set -- $(orbit "$F" $(start PD))
diag "f $F: AUTO p2p $AP2P bias +-$ABIAS stable $ASTAB; integration p2p $1 bias $2 moved $3"
[ "$ASTAB" = 1 ] && awk -v p="$1" -v q="$AP2P" -v a="$2" -v b="$ABIAS" -v m="$3" \
  'BEGIN {if (a < 0) a = -a; if (b < 0) b = -b
          exit !(b > 1 && p - q < 1e-5 && q - p < 1e-5 && a - b < 1e-5 && b - a < 1e-5 && m < 1e-8)}'
ok $? "between the PD and the BP (f = 13.85): integration finds AUTO's stable asymmetric orbit"
uz upper 13.85 | awk '{exit !($4 == 0)}'
ok $? "AUTO's symmetric orbit is unstable at f = 13.85"
F=$(awk -v f="$PD" 'BEGIN {printf "%.8f", f - 0.02}')
set -- $(orbit "$F" $(start PD))
diag "f $F: integration from the PD orbit: p2p $1 bias $2 moved $3"
awk -v m="$3" 'BEGIN {exit !(m > 1e-4)}'
ok $? "below the period doubling (f_PD - 0.02): no period-1 orbit"

# The check start: the large-amplitude orbit at f = 15 from another state
# continues to the upper branch's orbit at f = 40 (the same branch).
lines check | awk '{d = $3 - $6; exit !(NF == 7 && d < 1e-5 && d > -1e-5)}'
ok $? "the orbit at f = 15 from (90 deg, 8000 deg/t) is on the upper branch"

# --- AUTO against aj-sweep's shooting at the stable labelled points: the
# lower branch up to f = 15 and the upper one from f = 20 (past the fold,
# where the sweep's start from the linear orbit finds it).  p2p to 1e-5
# deg (measured: at most 1.2e-6; AUTO's collocation at NTST = 100 moves
# p2p by at most 3e-6 deg against NTST = 200), the largest Floquet
# multiplier to 1e-5 (AUTO prints 6 digits).
for pt in "lower 1" "lower 2" "lower 5" "lower 10" "lower 15" "upper 20" "upper 30" "upper 40"; do
  set -- $pt
  set -- $(uz "$1" "$2")
  A="$*"
  set -- $("$BIN/aj-sweep" --fmin "$1" --fmax "$1" --points 1 --method shooting --accuracy 1e-9 \
             --quiet | grep -v '^#' | awk '{print $1, $2, $3, $NF}')
  diag "f $1: AUTO $A; aj-sweep p2p $2 bias $3 floquet $4"
  echo "$A" | awk -v p="$2" -v b="$3" -v m="$4" '{d = $2 - p; e = $3 - b; g = $5 - m
    exit !($4 == 1 && d < 1e-5 && d > -1e-5 && e < 1e-5 && e > -1e-5 && g < 1e-5 && g > -1e-5)}'
  ok $? "AUTO = aj-sweep shooting at f = $1 (p2p, bias to 1e-5 deg; Floquet to 1e-5)"
done

# --- Events against aj-sweep --continue.  sweep_events FILE: TYPE F of the
# rows whose last column (event) is not '-'; auto_events FILE: TYPE F of
# run.py's event lines.  distinct RTOL: sorted by type and f, events of
# one type closer than RTOL f are one (the mirrored PD pair).
sweep_events () { awk '!/^#/ && NF >= 3 && $NF != "-" {print $NF, $1}' "$1"; }
auto_events () { awk '$1 == "event" {print $2, $3}' "$1"; }
distinct () {
  sort -k1,1 -k2,2g | awk -v tol="$1" '
    $1 != t || $2 - f > tol * f {print; t = $1} {f = $2}'
}
# compare_events AUTO_OUT SWEEP_OUT RTOL: 0 when the distinct events match
# one to one, with the same type and f within RTOL f.  RTOL 1e-4: AUTO's
# events do not move by 1e-8 relative from NTST = 100 to 400, so the
# tolerance is the toolkit's location (bisection of a test function);
# 1e-4 f is 1.4e-3 at the BP, 240 times less than the nearest other
# event (PD, 0.33 away), so no event can match another.
compare_events () {
  auto_events "$1" | distinct "$3" > "$TMP/ev-auto"
  sweep_events "$2" | distinct "$3" > "$TMP/ev-sweep"
  diag "AUTO: $(tr '\n' ' ' < "$TMP/ev-auto")"
  diag "sweep: $(tr '\n' ' ' < "$TMP/ev-sweep")"
  [ "$(wc -l < "$TMP/ev-auto")" = "$(wc -l < "$TMP/ev-sweep")" ] || return 1
  paste -d ' ' "$TMP/ev-auto" "$TMP/ev-sweep" | awk -v tol="$3" '
    {d = $2 - $4; if (d < 0) d = -d; if ($1 != $3 || d > tol * $2) bad = 1} END {exit bad}'
}
# The function itself, on aj-sweep-shaped files made from AUTO's events:
# it passes them, and fails a moved event, a missing one and an extra one.
fake () {   # fake SHIFT DROP EXTRA: rows freq p2p bias stable event
  awk -v shift="$1" -v drop="$2" -v extra="$3" '
    BEGIN {print "# freq p2p_deg bias_deg stable event"; print "1 29 0 1 -"}
    $1 == "event" && $2 != drop {f = $3; if ($2 == "BP") f *= 1 + shift
                                 printf "%.10g %s %s 1 %s\n", f, $4, $5, $2
                                 printf "%.10g %s %s 1 -\n", f + 0.1, $4, $5}
    END {if (extra != "") print "20 100 0 1", extra}' "$TMP/peer.txt"
}
fake 0 "" "" > "$TMP/sw"
compare_events "$TMP/peer.txt" "$TMP/sw" 1e-4
ok $? "compare_events passes AUTO's own events in aj-sweep's columns"
fake 2e-4 "" "" > "$TMP/sw"
! compare_events "$TMP/peer.txt" "$TMP/sw" 1e-4
ok $? "compare_events fails a BP moved by 2e-4 f"
fake 0 PD "" > "$TMP/sw"
! compare_events "$TMP/peer.txt" "$TMP/sw" 1e-4
ok $? "compare_events fails a missing PD"
fake 0 "" NS > "$TMP/sw"
! compare_events "$TMP/peer.txt" "$TMP/sw" 1e-4
ok $? "compare_events fails an extra NS"
if "$BIN/aj-sweep" --help 2> /dev/null | grep -q -- '--continue'; then
  "$BIN/aj-sweep" --continue --fmin 1 --fmax 40 --quiet -o "$TMP/cont.txt"
  ok $? "aj-sweep --continue --fmin 1 --fmax 40 runs"
  compare_events "$TMP/peer.txt" "$TMP/cont.txt" 1e-4
  ok $? "aj-sweep --continue finds AUTO's events (type, f to 1e-4 relative)"
  # The second period doubling closely: on aj-sweep's period-2 branches
  # (their comments say period 2T), at AUTO's f to 2e-7.  Measured: 7e-8
  # apart (AUTO 13.64214978 at NTST 100 and 200 alike, aj-sweep
  # 13.6421498503, which two-period shooting confirms to 3e-9 in t-cont):
  # AUTO's location on the doubled orbit, not the toolkit's.
  awk '/^# branch = / { p2 = /period 2T/ } !/^#/ && NF && p2 && $NF == "PD" { print $1 }' \
    "$TMP/cont.txt" > "$TMP/pd2"
  diag "period-2 branches' PD: $(tr '\n' ' ' < "$TMP/pd2")(AUTO $PD2)"
  [ "$(wc -l < "$TMP/pd2")" = 2 ] && awk -v a="$PD2" '{ d = $1 - a; if (d > 2e-7 || d < -2e-7) bad = 1 }
    END { exit bad }' "$TMP/pd2"
  ok $? "the period-2 branches' PD at AUTO's f to 2e-7"
else
  skip "aj-sweep --continue against AUTO's events" "aj-sweep has no --continue"
  skip "the period-2 branches' PD against AUTO's" "aj-sweep has no --continue"
fi
done_testing
