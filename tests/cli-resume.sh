# cli-resume.sh: no lost results.  aj-map and aj-sweep with -o FILE write
# whole rows to FILE.part, flushed as they finish; an interrupted run
# (SIGINT, SIGTERM, SIGKILL) leaves every finished row there, parseable;
# --resume continues it and gives the uninterrupted run's file byte for
# byte; a header that does not match is refused; a finished run replaces
# FILE in one rename.
. "$top_srcdir/tests/lib.sh"

# Big enough to take a few seconds on one core, so that a signal lands
# mid-run; --threads 1 keeps the timing predictable.  The sweep integrates:
# auto's harmonic balance finishes its 300 points in 0.1 s, before the
# signal (2.7 s integrating).
MAP="--x eta_p:0.01:1000:40 --y freq:0.01:100:40 --metric p2p,bias --accuracy 1e-6 --threads 1"
SWEEP="--points 300 --accuracy 1e-7 --method integrate"

"$BIN/aj-map" $MAP -o "$TMP/map-ref" 2> /dev/null
ok $? "reference map"
"$BIN/aj-sweep" $SWEEP -o "$TMP/sweep-ref" 2> /dev/null
ok $? "reference sweep"

# interrupt TOOL SIGNAL FILE ARGS...: start, wait for the first finished
# row, deliver SIGNAL; sets $status to the tool's exit status.
interrupt () {
  tool=$1 sig=$2 file=$3; shift 3
  $UNIGNORE "$BIN/$tool" "$@" -o "$file" 2> "$TMP/err" &
  pid=$!
  n=0
  # wait for the header and at least one row past it
  until [ -f "$file.part" ] && [ "$(grep -vc '^#' "$file.part")" -ge 2 ]; do
    sleep 0.05; n=$((n + 1)); [ $n -lt 400 ] || break
  done
  kill -"$sig" $pid 2> /dev/null
  wait $pid
  status=$?
}

# complete_rows FILE NX: the file is a header and whole rows (NX lines and a blank)
complete_rows () {
  awk -v nx="$2" '/^#/ { if (data) bad = 1; next }
    { data = 1 }
    NF == 0 { if (n != nx) bad = 1; n = 0; rows++; next }
    { if (NF != 4) bad = 1; n++ }
    END { exit bad || n != 0 || rows < 1 }' "$1"
}

for sig in INT TERM KILL; do
  rm -f "$TMP/map" "$TMP/map.part"
  interrupt aj-map $sig "$TMP/map" $MAP
  case $sig in INT) want=130;; TERM) want=143;; KILL) want=137;; esac
  ok $(( status != want )) "aj-map: SIG$sig ends the run (exit $status)"
  ok $([ ! -e "$TMP/map" ] && [ -f "$TMP/map.part" ]; echo $?) \
    "aj-map: SIG$sig: FILE untouched, the finished rows in FILE.part"
  if [ $sig != KILL ]; then
    complete_rows "$TMP/map.part" 40
    ok $? "aj-map: SIG$sig: FILE.part is the header and whole rows"
    grep -q 'with --resume' "$TMP/err"
    ok $? "aj-map: SIG$sig: stderr says how to continue"
  fi
  "$BIN/aj-map" $MAP -o "$TMP/map" 2> "$TMP/err"
  ok $(( $? != 2 )) "aj-map: SIG$sig: a new run refuses to overwrite FILE.part"
  "$BIN/aj-map" $MAP -o "$TMP/map" --resume 2> "$TMP/err"
  ok $? "aj-map: SIG$sig: --resume finishes the run"
  cmp -s "$TMP/map" "$TMP/map-ref"
  ok $? "aj-map: SIG$sig: the resumed file equals the uninterrupted one byte for byte"
  ok $([ ! -e "$TMP/map.part" ]; echo $?) "aj-map: SIG$sig: FILE.part renamed away"
done

# A row cut short by a kill is dropped on resume, and recomputed.
rm -f "$TMP/map"
H=$(grep -c '^#' "$TMP/map-ref")
head -n $((H + 3 * 41 + 5)) "$TMP/map-ref" > "$TMP/map.part"
printf '0.0316 0.01 12.' >> "$TMP/map.part"
"$BIN/aj-map" $MAP -o "$TMP/map" --resume 2> /dev/null && cmp -s "$TMP/map" "$TMP/map-ref"
ok $? "aj-map: --resume drops the partial row and recomputes it"

# A .part file killed before its header was out holds no rows: resumed from
# the start (empty, or a prefix of the header).
for cut in 0 100; do
  rm -f "$TMP/map"
  head -c $cut "$TMP/map-ref" > "$TMP/map.part"
  "$BIN/aj-map" $MAP -o "$TMP/map" --resume 2> /dev/null && cmp -s "$TMP/map" "$TMP/map-ref"
  ok $? "aj-map: --resume of a .part holding $cut bytes of the header starts over"
done

# A different run is refused, and the .part file is left alone.
interrupt aj-map TERM "$TMP/map" $MAP
cp "$TMP/map.part" "$TMP/keep"
"$BIN/aj-map" $MAP --eta-p 2 -o "$TMP/map" --resume > "$TMP/out" 2> "$TMP/err"
ok $(( $? != 2 )) "aj-map: --resume with another parameter exits 2"
grep -q "different run" "$TMP/err" && grep -q "eta_p = 2" "$TMP/err" && [ ! -s "$TMP/out" ]
ok $? "aj-map: the refusal names the differing header line"
cmp -s "$TMP/map.part" "$TMP/keep"
ok $? "aj-map: the refused .part file is unchanged"
"$BIN/aj-map" ${MAP%--threads 1} --threads 2 -o "$TMP/map" --resume 2> /dev/null
ok $? "aj-map: resumed with another thread count (threads are not part of the run)"
cmp -s "$TMP/map" "$TMP/map-ref"
ok $? "aj-map: ... and still equal byte for byte"

# --resume with nothing to resume starts a run; without -o it is refused.
rm -f "$TMP/map"
"$BIN/aj-map" $MAP -o "$TMP/map" --resume 2> /dev/null && cmp -s "$TMP/map" "$TMP/map-ref"
ok $? "aj-map: --resume without FILE.part runs from the start"
"$BIN/aj-map" $MAP --resume > "$TMP/out" 2> "$TMP/err"
ok $(( $? != 2 )) "aj-map: --resume without -o exits 2"
"$BIN/aj-map" $MAP --csv -o "$TMP/c" --resume > "$TMP/out" 2> "$TMP/err"
ok $(( $? != 2 )) "aj-map: --resume with --csv exits 2 (no header to check)"

# An existing FILE is replaced atomically: until the run is complete the
# old file stays whole under its name.
echo "old contents" > "$TMP/map"
interrupt aj-map TERM "$TMP/map" $MAP
[ "$(cat "$TMP/map")" = "old contents" ]
ok $? "aj-map: an interrupted run leaves the existing FILE as it was"
"$BIN/aj-map" $MAP -o "$TMP/map" --resume 2> /dev/null && cmp -s "$TMP/map" "$TMP/map-ref"
ok $? "aj-map: ... and the finished run replaces it"

for sig in INT TERM KILL; do
  rm -f "$TMP/sweep" "$TMP/sweep.part"
  interrupt aj-sweep $sig "$TMP/sweep" $SWEEP
  ok $(( status < 128 )) "aj-sweep: SIG$sig ends the run (exit $status)"
  if [ $sig != KILL ]; then
    awk '/^#/ { if (data) bad = 1; next } { data = 1; if (NF != 20) bad = 1 } END { exit bad }' \
      "$TMP/sweep.part"
    ok $? "aj-sweep: SIG$sig: FILE.part is the header and whole rows"
  fi
  "$BIN/aj-sweep" $SWEEP -o "$TMP/sweep" --resume 2> /dev/null
  ok $? "aj-sweep: SIG$sig: --resume finishes the run"
  cmp -s "$TMP/sweep" "$TMP/sweep-ref"
  ok $? "aj-sweep: SIG$sig: the resumed file equals the uninterrupted one byte for byte"
done
interrupt aj-sweep TERM "$TMP/sweep" $SWEEP
"$BIN/aj-sweep" $SWEEP --mu-m 2 -o "$TMP/sweep" --resume 2> "$TMP/err"
ok $(( $? != 2 )) "aj-sweep: --resume of a different run exits 2"

done_testing
