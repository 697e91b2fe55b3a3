# examples.sh: the examples run as a user would run them: bode.gp renders
# aj-bode output to a PNG; minimal.c (built by make check against the
# in-tree library) prints the default linearisation.
. "$top_srcdir/tests/lib.sh"

"$top_builddir/examples/minimal" > "$TMP/minimal" 2> "$TMP/err"
ok $? "examples/minimal runs"
grep -q '^k 2002$' "$TMP/minimal" && grep -q '^regime 1$' "$TMP/minimal"
ok $? "examples/minimal prints k = 2002, regime 1"

if [ -n "${GNUPLOT:-}" ] && command -v "$GNUPLOT" > /dev/null; then
  run aj-bode -o "$TMP/bode.dat"
  ok $status "aj-bode for the plot"
  "$GNUPLOT" -e "datafile='$TMP/bode.dat'; outfile='$TMP/bode.png'" \
    "$top_srcdir/examples/bode.gp" 2> "$TMP/gp.err"
  ok $(( $? || $(wc -c < "$TMP/gp.err") )) "bode.gp runs without complaint"
  # A PNG signature and more than an empty canvas.
  sig=$(head -c 4 "$TMP/bode.png" | od -An -c | tr -d ' ')
  [ "$sig" = "211PNG" ] && [ "$(wc -c < "$TMP/bode.png")" -gt 10000 ]
  ok $? "bode.png is a non-trivial PNG"
  AJ_BIN="$BIN" sh "$top_srcdir/examples/sweep.sh" "$TMP/sweep" 2> "$TMP/sw.err"
  ok $(( $? || $(wc -c < "$TMP/sw.err") )) "examples/sweep.sh runs without complaint"
  ok $(( $(ls "$TMP"/sweep/sweep-*.dat | wc -l) != 4 )) "four sweeps written"
  sig=$(head -c 4 "$TMP/sweep/sweep.png" | od -An -c | tr -d ' ')
  [ "$sig" = "211PNG" ] && [ "$(wc -c < "$TMP/sweep/sweep.png")" -gt 20000 ]
  ok $? "sweep.png is a non-trivial PNG"
else
  skip "aj-bode for the plot" "gnuplot not found"
  skip "bode.gp runs" "gnuplot not found"
  skip "bode.png" "gnuplot not found"
  skip "examples/sweep.sh" "gnuplot not found"
  skip "four sweeps" "gnuplot not found"
  skip "sweep.png" "gnuplot not found"
fi
done_testing
