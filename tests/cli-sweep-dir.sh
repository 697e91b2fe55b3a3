# cli-sweep-dir.sh: aj-sweep --sweep up|down, slow sweeps that start each
# frequency from the orbit found at the one before.  On the default joint
# at full activation over f in [1, 40] (a fold of the resonance near f = 16,
# two stable orbits on a band below it) the up and down sweeps are the
# linear-seeded sweep outside the band and differ inside it, and both of
# their values there are attractors that aj-sim reaches from a start built
# from the row's own harmonics alone (another start, another tool's
# pipeline, and a plain integration that only an attractor draws in).
. "$top_srcdir/tests/lib.sh"

GRID="--fmin 1 --fmax 40 --points 80 --quiet"
for s in none up down; do
  "$BIN/aj-sweep" $GRID --sweep $s > "$TMP/$s" 2> "$TMP/$s.err"
  ok $? "--sweep $s: exit 0"
  grep -q "^# sweep = $s\$" "$TMP/$s"; ok $? "--sweep $s: in the header"
done

# Rows in the order swept: up ascends from fmin, down descends from fmax,
# over the same grid (the down rows reversed are the up rows' frequencies).
awk '!/^#/ { if (n && !($1 > prev)) bad++; prev = $1; f[n++] = $1 }
     END { exit !(n == 80 && f[0] == 1 && f[79] == 40 && !bad) }' "$TMP/up"
ok $? "--sweep up: 80 rows from fmin up to fmax"
grep -v '^#' "$TMP/down" | tac > "$TMP/down.asc"
grep -v '^#' "$TMP/up" > "$TMP/up.rows"
grep -v '^#' "$TMP/none" > "$TMP/none.rows"
[ "$(cut -d' ' -f1 "$TMP/down.asc")" = "$(cut -d' ' -f1 "$TMP/up.rows")" ]
ok $? "--sweep down: the same frequencies from fmax down to fmin"

# The columns compared: p2p 2, bias 3, ext 4, fl 5.  Each sweep finds the
# orbit to the default --accuracy of 1e-4 deg, so two sweeps on the same
# orbit agree to 2e-4 deg; two orbits of the band differ by tens of
# degrees in p2p (1 deg is the threshold: far from either).
paste "$TMP/none.rows" "$TMP/up.rows" "$TMP/down.asc" > "$TMP/all"
# The band: where up and down both found an orbit and they differ.
awk 'function d(a, b) { return a > b ? a - b : b - a }
     $22 != "nan" && $42 != "nan" && d($22, $42) > 1 { print $1 }' "$TMP/all" > "$TMP/band"
band_lo=$(head -n 1 "$TMP/band"); band_hi=$(tail -n 1 "$TMP/band")
diag "band on this grid: $(tr '\n' ' ' < "$TMP/band")"
# The issue's AUTO-07p run (an independent continuation code) puts the fold
# of the lower branch near f = 16 and the upper branch's end (a branch
# point near 14, then the asymmetric pair) below 14: the band lies in
# [13, 17], reaches above 15.5 and below 14.5, and is one stretch of the grid.
awk -v lo="$band_lo" -v hi="$band_hi" -v n="$(wc -l < "$TMP/band")" '
  $1 >= lo && $1 <= hi { k++ }
  END { exit !(n >= 3 && lo >= 13 && hi <= 17 && lo < 14.5 && hi > 15.5 && k == n) }' "$TMP/all"
ok $? "up and down differ on one stretch of the grid, f $band_lo .. $band_hi, inside [13, 17]"

# Outside the band, wherever the linear-seeded sweep found an orbit, the
# three sweeps are the same orbit; inside it, up is the linear-seeded
# sweep's small orbit and down the large one.
awk -v lo="$band_lo" -v hi="$band_hi" '
  function d(a, b) { return a > b ? a - b : b - a }
  $2 == "nan" || ($1 >= lo && $1 <= hi) { next }
  { n++; for (c = 2; c <= 5; c++)
      if (!(d($c, $(c + 20)) <= 2e-4 && d($c, $(c + 40)) <= 2e-4)) bad++ }
  END { print n; exit !(n >= 70 && !bad) }' "$TMP/all" > "$TMP/n"
ok $? "outside the band up = down = none within 2e-4 deg (p2p, bias, ext, fl; $(cat "$TMP/n") frequencies)"
awk -v lo="$band_lo" -v hi="$band_hi" '
  function d(a, b) { return a > b ? a - b : b - a }
  $1 >= lo && $1 <= hi { for (c = 2; c <= 5; c++) if (!(d($c, $(c + 20)) <= 2e-4)) bad++
                         if (!($42 > $22 + 50 && $40 < 1 && $60 < 1)) bad++ }
  END { exit bad > 0 }' "$TMP/all"
ok $? "on the band up is the linear-seeded orbit, down one 50 deg larger, both with Floquet max < 1"

# A start on either orbit from its row's fundamental alone, at drive phase
# 0: theta = theta_rest + bias + amp1 sin(phase1), omega = amp1 w
# cos(phase1).  aj-sim --steady from it, by shooting and by plain
# integration, prints one steady period; its sampled max - min is p2p low
# by at most amp1 (2 pi k / N)^2 / 8 per extremum for a harmonic k of N =
# 4000 samples, 3e-5 deg for amp1 75 deg and the low harmonics that carry
# the orbit (thd below 0.1), so it is the row's p2p within 1e-4 (its own
# accuracy) + 1e-4 (the row's) + 6e-5: 3e-4.
f=$(awk -v lo="$band_lo" -v hi="$band_hi" '$1 >= lo && $1 <= hi { f[n++] = $1 } END { print f[int(n / 2)] }' "$TMP/all")
for s in up down; do
  rows=$TMP/up.rows; [ $s = down ] && rows=$TMP/down.asc
  set -- $(awk -v f="$f" '$1 == f' "$rows")
  p2p=$2
  start=$(awk -v f="$f" -v b="$3" -v a="$6" -v p="$7" 'BEGIN { pi = atan2(0, -1)
            printf "--theta0 %.17g --omega0 %.17g", 90 + b + a * sin(p * pi / 180),
                   a * 2 * pi * f * cos(p * pi / 180) }')
  for m in shooting integrate; do
    "$BIN/aj-sim" --steady --freq "$f" --method $m $start --periods 1 \
      --samples-per-period 4000 > "$TMP/sim" 2> "$TMP/sim.err"
    got=$(awk '!/^#/ { if (!n || $2 > hi) hi = $2; if (!n || $2 < lo) lo = $2; n++ }
               END { printf "%.10g", hi - lo }' "$TMP/sim")
    awk -v a="$got" -v b="$p2p" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 3e-4) }'
    ok $? "f $f: --sweep $s's p2p $p2p is the orbit aj-sim --method $m reaches from its fundamental ($got)"
  done
done

# --method hb follows the same branch from the previous orbit's harmonics:
# the down sweep's large orbits, to both methods' accuracy.
"$BIN/aj-sweep" $GRID --sweep down --method hb > "$TMP/hb" 2> /dev/null
grep -v '^#' "$TMP/hb" | tac | paste - "$TMP/down.asc" | awk -v lo="$band_lo" -v hi="$band_hi" '
  function d(a, b) { return a > b ? a - b : b - a }
  $1 >= lo && $1 <= hi { n++; for (c = 2; c <= 5; c++) if (!(d($c, $(c + 20)) <= 2e-4)) bad++ }
  END { exit !(n >= 3 && !bad) }'
ok $? "--method hb --sweep down: the large orbits on the band within 2e-4 deg of auto's"

# After a failed point the next starts on the linear orbit: the up sweep
# fails where the linear-seeded one does above the fold, and at the next
# frequency both find the same orbit.
awk 'failed && $22 != "nan" && $2 != "nan" { d = $2 - $22; if (d < 0) d = -d; n++; if (d > 2e-4) bad++ }
     { failed = $22 == "nan" }
     END { exit !(n >= 1 && !bad) }' "$TMP/all"
ok $? "after a failed point the up sweep restarts on the linear orbit (the linear-seeded sweep's orbit)"

# --params replays a sweep, and --resume rebuilds the orbit it starts from:
# the resumed file is the uninterrupted one.  Cut after 4 rows (f 20 down
# to 16.6), the 5th (f 15.5) is on the band's large orbit, which a start
# on the linear orbit does not reach (the band test above).
"$BIN/aj-sweep" --params "$TMP/down" --quiet > "$TMP/replay" 2> /dev/null
cmp -s "$TMP/replay" "$TMP/down"; ok $? "--params of a down sweep replays it byte for byte"
SHORT="--fmin 10 --fmax 20 --points 12 --sweep down --quiet"
"$BIN/aj-sweep" $SHORT -o "$TMP/r" 2> /dev/null
awk '!/^#/ && ++n > 4 { exit } { print }' "$TMP/r" > "$TMP/r2.part"
"$BIN/aj-sweep" $SHORT -o "$TMP/r2" --resume 2> /dev/null && cmp -s "$TMP/r" "$TMP/r2" \
  && awk '!/^#/ && ++n == 5 { exit !($1 < 16 && $1 > 15 && $2 > 100) }' "$TMP/r"
ok $? "--resume of a down sweep after 4 rows equals the uninterrupted run (its 5th row on the large orbit)"

done_testing
