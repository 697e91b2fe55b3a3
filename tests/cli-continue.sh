# cli-continue.sh: aj-sweep --continue from the shell.  The branch diagram
# of the default joint at a = 1 over f = 1..40: its layout (a comment and a
# block a branch, the columns branch, stable, event at the end, stable as
# the floquet column says), its events against plain sweeps that know
# nothing of continuation (the fold is where a sweep from the linear orbit
# jumps off the low branch; slow sweeps up and down differ exactly between
# the located events), the period-2 branches from the period doublings
# (marked, starting on the PD's row, stable exactly down to their own
# PD), --over against single points, and the usage errors.  The library's numbers (every event against shooting's
# multipliers) are checked in t-cont.
. "$top_srcdir/tests/lib.sh"

rows () { grep -v '^#' "$1" | grep -v '^$'; }

run aj-sweep --continue --fmin 1 --fmax 40 --accuracy 1e-6
cp "$TMP/out" "$TMP/frc"
[ $status = 0 ] && [ ! -s "$TMP/err" ]
ok $? "a = 1, f 1..40: exit 0, nothing on stderr ($(head -c 200 "$TMP/err"))"
grep -q '^# continue = freq:1:40$' "$TMP/frc" && grep -q '^# branch_switch = yes$' "$TMP/frc" \
  && grep -q '^# max_step = 0.05' "$TMP/frc"
ok $? "the header names the continuation's settings"
grep '^# freq p2p_deg ' "$TMP/frc" | grep -q 'floquet branch stable event$'
ok $? "the columns end with branch, stable, event"
nb=$(grep -c '^# branch = ' "$TMP/frc")
nblank=$(grep -c '^$' "$TMP/frc")
[ "$nb" = 6 ] && [ "$nblank" = 5 ]
ok $? "six branches, a blank line between them ($nb, $nblank)"
# Each block (between blank lines) is one branch, numbered in order.
awk 'BEGIN { b = 1 } /^$/ { b++; next } /^#/ { next }
     $(NF - 2) != b { bad = 1 } END { exit bad }' "$TMP/frc"
ok $? "each block's rows carry its branch number"
# (an event's row has a multiplier on the unit circle: either way; so has
# a period-2 branch's first row, the PD's orbit over two periods)
awk '/^# branch = / { first = 1; next } /^#/ || !NF { next }
     $NF == "-" && !(first && $(NF - 2) > 4) { if (($(NF - 1) == 1) != ($20 < 1)) bad = 1 }
     { first = 0 } END { exit bad }' "$TMP/frc"
ok $? "stable is 1 exactly where the largest multiplier (floquet) is below 1"
events=$(rows "$TMP/frc" | awk '$NF != "-" { printf "%s%s", sep, $NF; sep = " " }')
[ "$events" = "LP BP PD PD PD PD" ]
ok $? "events in branch order: LP BP PD PD PD PD ($events)"
# The period-2 branches: marked in their comments (and only they), one
# from each PD of branches 3 and 4, its first row that PD's (every column
# but branch, stable, event and floquet, the multiplier now over two
# periods: the same orbit to rounding), stable from there exactly down to
# its own PD (f_pd2 < f < f_pd; AUTO-07p finds it at 13.642).
[ "$(grep -c '^# branch = [56] from a period doubling, period 2T, freq ' "$TMP/frc")" = 2 ] \
  && [ "$(grep -c 'period 2T' "$TMP/frc")" = 2 ]
ok $? "branches 5 and 6 from the period doublings, marked period 2T"
awk '/^#/ || !NF { next }
     $NF == "PD" && $(NF - 2) <= 4 { pd[$(NF - 2) + 2] = $0; next }
     $(NF - 2) > 4 && !seen[$(NF - 2)]++ { first[$(NF - 2)] = $0 }
     END { for (b = 5; b <= 6; b++) {
             if (!(b in pd) || !(b in first)) exit 1
             n = split(pd[b], x); split(first[b], y)
             for (k = 1; k <= 19; k++) { d = x[k] - y[k]; if (d < 0) d = -d
                                         if (d > 1e-9 * (1 + (x[k] < 0 ? -x[k] : x[k]))) exit 1 } }
           }' "$TMP/frc"
ok $? "each period-2 branch starts on the PD's row (its orbit and f to 1e-9)"
f_pd=$(rows "$TMP/frc" | awk '$NF == "PD" { print $1; exit }')
for b in 5 6; do
  rows "$TMP/frc" | awk -v b=$b -v pd="$f_pd" '$(NF - 2) == b && $NF == "PD" { pd2 = $1 }
    $(NF - 2) == b { n++; if (n > 1 && $NF == "-") { f[n] = $1; s[n] = $(NF - 1) } }
    END { for (i in f) if ((s[i] == 1) != (f[i] > pd2 && f[i] < pd)) bad = 1
          print "# branch " b ": PD at " pd2; exit bad || !(pd2 < pd && pd2 > pd - 0.1) }'
  ok $? "branch $b: stable exactly between its own PD and the first ($f_pd)"
done
rows "$TMP/frc" | awk '$NF == "-" || $NF == "LP" || $NF == "BP" || $NF == "PD" || $NF == "NS" { n++ }
  END { exit n != NR }'
ok $? "every event field is -, LP, BP, PD or NS"
f_lp=$(rows "$TMP/frc" | awk '$NF == "LP" { print $1 }')
f_bp=$(rows "$TMP/frc" | awk '$NF == "BP" { print $1 }')
diag "LP at f = $f_lp, BP at f = $f_bp"

# The fold, by a sweep that starts every point on the linear orbit: it
# finds the low branch just below the fold and must jump (to the high
# branch, p2p above 100 deg) just above it.
lo=$(awk -v f="$f_lp" 'BEGIN { print f - 1e-3 }') hi=$(awk -v f="$f_lp" 'BEGIN { print f + 1e-3 }')
p_lo=$("$BIN/aj-sweep" --fmin "$lo" --fmax "$lo" --points 1 --method shooting | rows /dev/stdin | awk '{ print $2 }')
p_hi=$("$BIN/aj-sweep" --fmin "$hi" --fmax "$hi" --points 1 --method shooting | rows /dev/stdin | awk '{ print $2 }')
p_lp=$(rows "$TMP/frc" | awk '$NF == "LP" { print $2 }')
awk -v a="$p_lo" -v b="$p_hi" -v c="$p_lp" 'BEGIN { exit !(a < c && c - a < 2 && b > 100) }'
ok $? "LP: 0.001 below it shooting finds the low branch (p2p $p_lo, fold $p_lp), above it jumps ($p_hi)"

# Hysteresis: slow sweeps up and down (--sweep, each point from the
# previous one's orbit) over 13..17 differ exactly on the band between the
# located events where the branches they follow end: the low branch's fold
# (up) and the period doubling of the asymmetric pair the down sweep takes
# past the branch point.  Below the PD the down sweep meets the
# period-doubled orbit, which no period-1 search converges to: those rows
# fail (nan), within 0.1 below it (AUTO-07p finds its second PD at
# 13.642).  Differ: more than 1 deg apart in p2p (the branches are 50 to
# 100 deg apart there; outside the band both sweeps land on one orbit, to
# the accuracy).
for way in up down; do
  "$BIN/aj-sweep" --fmin 13 --fmax 17 --points 81 --sweep $way --accuracy 1e-4 --quiet 2> /dev/null \
    | rows /dev/stdin | awk '{ print $1, $2 }' | sort -g > "$TMP/sweep-$way"
done
paste "$TMP/sweep-up" "$TMP/sweep-down" | awk -v lp="$f_lp" -v pd="$f_pd" '
  $1 != $3 { bad = "grids differ" }
  $2 == "nan" || $4 == "nan" { if ($2 == "nan" || $1 > pd || $1 < pd - 0.1) bad = bad " nan at " $1; next }
  { d = $2 - $4; if (d < 0) d = -d; differ = d > 1; inside = $1 > pd && $1 < lp
    if (differ != inside) bad = bad " at " $1; if (inside) n++ }
  END { if (bad) print "# " bad; print "# " n " points on the band"; exit bad != "" || n < 40 }'
ok $? "--sweep up and down differ exactly between the PD ($f_pd) and the LP ($f_lp)"

# --branch-switch no: the two ends' branches alone.
run aj-sweep --continue --fmin 1 --fmax 40 --accuracy 1e-6 --branch-switch no
[ $status = 0 ] && [ "$(grep -c '^# branch = ' "$TMP/out")" = 2 ] \
  && [ "$(rows "$TMP/out" | awk '$NF != "-" { printf "%s ", $NF }')" = "LP BP " ]
ok $? "--branch-switch no: two branches, LP and BP"

# --over amplitude at f = 10: the first column is the amplitude, and a
# stable row equals a single point's steady state at that amplitude.
run aj-sweep --continue --over amplitude:0.2:0.8 --fmin 10 --accuracy 1e-6 --header-row
[ $status = 0 ] && grep -v '^#' "$TMP/out" | head -1 | grep -q '^amplitude p2p_deg '
ok $? "--over amplitude: the first column is amplitude"
set -- $(rows "$TMP/out" | awk 'NR > 1 && $(NF - 1) == 1 && $1 > 0.45 { print $1, $2; exit }')
a=$1 p=$2
p1=$("$BIN/aj-sweep" --amplitude "$a" --fmin 10 --fmax 10 --points 1 --method shooting --accuracy 1e-6 \
     | rows /dev/stdin | awk '{ print $2 }')
# both within --accuracy 1e-6 deg of the orbit: 2e-6 apart at most
close "$p" "$p1" 2e-6
ok $? "--over amplitude: at a = $a p2p $p as a single shooting point's $p1"

# --csv: no comments, no blank lines, the event a field.
run aj-sweep --continue --fmin 1 --fmax 40 --accuracy 1e-3 --csv
[ $status = 0 ] && ! grep -q '^#' "$TMP/out" && ! grep -q '^$' "$TMP/out" \
  && awk -F, '{ if (NF != 23) bad = 1 } END { exit bad }' "$TMP/out" && grep -q ',LP$' "$TMP/out"
ok $? "--csv: 23 fields a row, no comments or blank lines, the events as words"
run aj-sweep --continue --fmin 1 --fmax 40 --accuracy 1e-3 --tau 0.1
grep '^# freq p2p_deg ' "$TMP/out" | grep -q 'floquet freq_hz branch stable event$' \
  && rows "$TMP/out" | awk '{ d = $21 / ($1 * 10) - 1; if (d > 1e-11 || d < -1e-11) bad = 1 } END { exit bad }'
ok $? "--tau: freq_hz before branch, f / tau"

# Two branches at a time (--threads 2) follow the same branches as one
# after the other (--threads 1), to the byte: the default diagram (the
# ends' branches, then the BP's two sides, in parallel), a range one branch
# spans (the high end's, on the low end's, dropped), a = 1.4 (no branch
# from the low end: the high end's is the first, then a seed's), and over
# a parameter.
for args in "--fmin 1 --fmax 40" "--fmin 1 --fmax 5" "--fmin 5 --fmax 30 --amplitude 1.2" \
            "--fmin 1 --fmax 40 --amplitude 1.4" "--over amplitude:0.5:1.5 --fmin 14"; do
  run aj-sweep --continue $args --accuracy 1e-3 --threads 1
  cp "$TMP/out" "$TMP/one"
  run aj-sweep --continue $args --accuracy 1e-3 --threads 2
  [ $status = 0 ] && [ -s "$TMP/one" ] && cmp -s "$TMP/one" "$TMP/out"
  ok $? "--threads 2 = --threads 1, byte for byte ($args: $(grep -c '^# branch = ' "$TMP/out") branches)"
done

# Usage errors: exit 2, one line on stderr, nothing on stdout.
usage () {
  run aj-sweep "$@"
  [ $status = 2 ] && [ ! -s "$TMP/out" ] && [ "$(wc -l < "$TMP/err")" = 1 ]
  ok $? "refused: $* ($(head -c 150 "$TMP/err"))"
}
usage --over amplitude:0.2:0.8
usage --branch-switch no
usage --max-step 0.1
usage --threads 2
usage --continue --threads -1
usage --continue --over foo:1:2
usage --continue --over amplitude:0.8:0.2
usage --continue --over amplitude:0.8
usage --continue --branch-switch maybe
usage --continue --max-step 0
usage --continue --fmin 2 --fmax 1
usage --continue -o "$TMP/x" --resume
done_testing
