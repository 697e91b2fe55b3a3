# examples.sh: the examples run as a user would run them: bode.gp renders
# aj-bode output to a PNG; minimal.c (built by make check against the
# in-tree library) prints the default linearisation.
. "$top_srcdir/tests/lib.sh"

"$top_builddir/examples/minimal" > "$TMP/minimal" 2> "$TMP/err"
ok $? "examples/minimal runs"
grep -q '^k 2002$' "$TMP/minimal" && grep -q '^regime 1$' "$TMP/minimal"
ok $? "examples/minimal prints k = 2002, regime 1"

# png FILE BYTES: a PNG signature and more than BYTES (an empty canvas is less)
png () {
  [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ] && [ "$(wc -c < "$1")" -gt "$2" ]
}

if [ -n "${GNUPLOT:-}" ] && command -v "$GNUPLOT" > /dev/null; then
  run aj-bode -o "$TMP/bode.dat"
  ok $status "aj-bode for the plot"
  "$GNUPLOT" -e "datafile='$TMP/bode.dat'; outfile='$TMP/bode.png'" \
    "$top_srcdir/examples/bode.gp" 2> "$TMP/gp.err"
  ok $(( $? || $(wc -c < "$TMP/gp.err") )) "bode.gp runs without complaint"
  png "$TMP/bode.png" 10000
  ok $? "bode.png is a non-trivial PNG"
  AJ_BIN="$BIN" sh "$top_srcdir/examples/sweep.sh" "$TMP/sweep" 2> "$TMP/sw.err"
  ok $(( $? || $(wc -c < "$TMP/sw.err") )) "examples/sweep.sh runs without complaint"
  ok $(( $(ls "$TMP"/sweep/sweep-*.dat | wc -l) != 4 )) "four sweeps written"
  png "$TMP/sweep/sweep.png" 20000
  ok $? "sweep.png is a non-trivial PNG"
  AJ_BIN="$BIN" sh "$top_srcdir/examples/frc.sh" "$TMP/frc" 2> "$TMP/frc.err"
  ok $(( $? || $(wc -c < "$TMP/frc.err") )) "examples/frc.sh runs without complaint"
  png "$TMP/frc/frc.png" 20000 && [ "$(grep -c '^# branch = ' "$TMP/frc/frc.dat")" -ge 6 ] \
    && [ "$(grep -c '^# branch = .*period 2T' "$TMP/frc/frc.dat")" = 2 ]
  ok $? "frc.png is a non-trivial PNG, of six branches or more, two of period 2T"
  AJ_BIN="$BIN" sh "$top_srcdir/examples/joints.sh" "$TMP/joints" 2> "$TMP/jt.err"
  ok $(( $? || $(wc -c < "$TMP/jt.err") )) "examples/joints.sh runs without complaint"
  png "$TMP/joints/joints.png" 20000
  ok $? "joints.png is a non-trivial PNG"
else
  skip "aj-bode for the plot" "gnuplot not found"
  skip "bode.gp runs" "gnuplot not found"
  skip "bode.png" "gnuplot not found"
  skip "examples/sweep.sh" "gnuplot not found"
  skip "four sweeps" "gnuplot not found"
  skip "sweep.png" "gnuplot not found"
  skip "examples/frc.sh" "gnuplot not found"
  skip "frc.png" "gnuplot not found"
  skip "examples/joints.sh" "gnuplot not found"
  skip "joints.png" "gnuplot not found"
  AJ_BIN="$BIN" sh "$top_srcdir/examples/joints.sh" "$TMP/joints" 2> "$TMP/jt.err"
fi
# The worked joints' numbers, in hertz: the robot joint's tau is 0.5 s, so
# the dimensionless 0.01..100 is 0.02..200 Hz; at a = 0.1 the nonlinear
# fundamental sits on the linear one (within 2 %) for both joints.
for j in knee:1 robot:0.5; do
  name=${j%%:*} tau=${j#*:}
  f="$TMP/joints/$name-sweep-a0.1.dat"
  grep -q '^# freq .* freq_hz$' "$f" && grep -q "^# tau_s = $tau\$" "$f" \
    && awk -v t="$tau" '!/^#/ { n++; if (n == 1) lo = $NF; hi = $NF; if (($NF - $1 / t) ^ 2 > 1e-20 * $NF * $NF) bad = 1 }
       END { exit bad || !((lo - 0.01 / t) ^ 2 < 1e-20 && (hi - 100 / t) ^ 2 < 1e-16) }' "$f"
  ok $? "$name joint: frequencies in hertz (0.01/tau to 100/tau, tau = $tau s)"
  awk '!/^#/ { e = $6 / $10 - 1; if (e < 0) e = -e; if (e > m) m = e } END { exit !(m < 0.02) }' "$f"
  ok $? "$name joint: at a = 0.1 amp1 within 2 % of the linear prediction"
done
done_testing
