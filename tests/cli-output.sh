# cli-output.sh: what -o FILE may do to what is at FILE.  A regular file or
# a missing name is replaced in one rename; a device, FIFO or other special
# file is written in place and never replaced; a symlink is followed and
# stays a link; a directory or '' is refused before any work.  Record tools
# lock FILE.part, so two runs on one -o cannot mix; a resume of a .part
# holding only its header writes the header once; --merge refuses junk
# after a shard's rows; no failure leaves a temporary behind; a signal the
# caller ignored stays ignored.
. "$top_srcdir/tests/lib.sh"

M="--x eta_p:0.01:1000:5 --y freq:0.01:100:6 --quiet"
D="$TMP/o"

# leftovers DIR: no temporary (*.tmp*, *.part) is left in DIR
leftovers () {
  [ -z "$(find "$1" \( -name '*.tmp*' -o -name '*.part' \) -print)" ]
}

"$BIN/aj-linear" > "$TMP/lin-ref" && "$BIN/aj-map" $M > "$TMP/map-ref" \
  && "$BIN/aj-sweep" --points 3 --quiet > "$TMP/sweep-ref"
ok $? "reference outputs"

# Each kind of target, for a tool writing one file at the end (aj-linear)
# and for the record tools (aj-map, aj-sweep).
for tool in aj-linear aj-map aj-sweep; do
  case $tool in
    aj-linear) args= ref=lin-ref ;;
    aj-map) args=$M ref=map-ref ;;
    aj-sweep) args="--points 3 --quiet" ref=sweep-ref ;;
  esac
  rm -rf "$D"; mkdir "$D"

  "$BIN/$tool" $args -o "$D/new" 2> /dev/null && cmp -s "$D/new" "$TMP/$ref"
  ok $? "$tool: -o a missing name creates it"
  echo old > "$D/reg"
  "$BIN/$tool" $args -o "$D/reg" 2> /dev/null && cmp -s "$D/reg" "$TMP/$ref"
  ok $? "$tool: -o a regular file replaces it"

  echo old > "$D/target"
  ln -s target "$D/link"
  "$BIN/$tool" $args -o "$D/link" 2> /dev/null
  ok $([ -L "$D/link" ] && cmp -s "$D/target" "$TMP/$ref"; echo $?) \
    "$tool: -o a symlink writes its target and the link stays a link"
  ln -s sub/dangling "$D/dlink"; mkdir "$D/sub"
  "$BIN/$tool" $args -o "$D/dlink" 2> /dev/null
  ok $([ -L "$D/dlink" ] && cmp -s "$D/sub/dangling" "$TMP/$ref"; echo $?) \
    "$tool: -o a dangling symlink creates its target"

  mkfifo "$D/fifo"
  timeout 20 cat "$D/fifo" > "$D/from-fifo" &
  reader=$!
  timeout 60 "$BIN/$tool" $args -o "$D/fifo" 2> /dev/null
  st=$?
  wait $reader
  ok $([ $st -eq 0 ] && [ -p "$D/fifo" ] && cmp -s "$D/from-fifo" "$TMP/$ref"; echo $?) \
    "$tool: -o a FIFO writes through it and it stays a FIFO"

  # /dev/null's own device numbers, made here: the test never touches /dev.
  if mknod -m 666 "$D/null" c 1 3 2> /dev/null; then
    "$BIN/$tool" $args -o "$D/null" 2> "$TMP/err"
    ok $([ $? -eq 0 ] && [ -c "$D/null" ] && [ ! -e "$D/null.part" ]; echo $?) \
      "$tool: -o a character device writes it in place; it stays a device"
  else
    skip "$tool: -o a character device" "mknod needs root"
  fi
  if mknod -m 666 "$D/full" c 1 7 2> /dev/null; then
    "$BIN/$tool" $args -o "$D/full" 2> "$TMP/err"
    ok $([ $? -eq 1 ] && [ -c "$D/full" ] && grep -q 'No space' "$TMP/err"; echo $?) \
      "$tool: -o a full device is a write error (exit 1); the device stays"
  else
    skip "$tool: -o a full device" "mknod needs root"
  fi

  mkdir "$D/dir"
  "$BIN/$tool" $args -o "$D/dir" > "$TMP/out" 2> "$TMP/err"
  ok $([ $? -eq 2 ] && [ -d "$D/dir" ] && [ -z "$(ls "$D/dir")" ] && grep -q 'directory' "$TMP/err"; echo $?) \
    "$tool: -o a directory is a usage error"
  bin=$(cd "$BIN" && pwd)
  (cd "$D" && "$bin/$tool" $args -o '' > "$TMP/out" 2> "$TMP/err")
  ok $([ $? -eq 2 ] && [ ! -s "$TMP/out" ] && [ ! -e "$D/.part" ]; echo $?) \
    "$tool: -o '' is a usage error"
  rm -f "$D/fifo" "$D/null" "$D/full"
  leftovers "$D"
  ok $? "$tool: no temporary left"
done

# -o '' is refused before the work: a slow run returns at once.
start=$(date +%s)
(cd "$D" && "$bin/aj-map" --x mu_m:0.1:10:60 --y freq:0.01:100:60 --quiet -o '' 2> /dev/null)
ok $([ $? -eq 2 ] && [ $(( $(date +%s) - start )) -lt 3 ] && [ ! -e "$D/.part" ]; echo $?) \
  "aj-map: -o '' refused before any work"

# --resume onto a .part holding the whole header and no row writes the
# header once (it was written twice).
rm -rf "$D"; mkdir "$D"
H=$(grep -c '^#' "$TMP/map-ref")
head -n "$H" "$TMP/map-ref" > "$D/r.dat.part"
"$BIN/aj-map" $M --resume -o "$D/r.dat" 2> /dev/null
ok $([ $? -eq 0 ] && [ "$(grep -c '^# aj-map' "$D/r.dat")" -eq 1 ] && cmp -s "$D/r.dat" "$TMP/map-ref"; echo $?) \
  "aj-map: --resume of a header-only .part writes the header once"
H=$(grep -c '^#' "$TMP/sweep-ref")
head -n "$H" "$TMP/sweep-ref" > "$D/s.dat.part"
"$BIN/aj-sweep" --points 3 --quiet --resume -o "$D/s.dat" 2> /dev/null
ok $([ $? -eq 0 ] && cmp -s "$D/s.dat" "$TMP/sweep-ref"; echo $?) \
  "aj-sweep: --resume of a header-only .part writes the header once"
"$BIN/aj-map" $M --shard 1/2 -o "$D/s1" && "$BIN/aj-map" $M --shard 2/2 -o "$D/s2"
H=$(grep -c '^#' "$D/s1")
head -n "$H" "$D/s1" > "$D/r1.part"
"$BIN/aj-map" $M --shard 1/2 --resume -o "$D/r1" 2> /dev/null \
  && "$BIN/aj-map" --merge -o "$D/merged" "$D/r1" "$D/s2" 2> /dev/null \
  && cmp -s "$D/merged" "$TMP/map-ref"
ok $? "aj-map: a shard resumed from its header alone merges"

# Two runs on one -o: the second is refused (exit 2, naming the process
# holding FILE.part) and the first finishes with the right file.  The
# first must still be running: shooting on a 24 x 24 grid takes about 2 s
# (auto's 16 x 16 took 0.2 s once rodas4 integrated its stiff points, and
# finished before the second started).
G="--x mu_m:0.1:10:24 --y freq:0.01:100:24 --method shooting --quiet --threads 1"
"$BIN/aj-map" $G -o "$D/cc-ref" 2> /dev/null
"$BIN/aj-map" $G -o "$D/cc" 2> /dev/null &
first=$!
n=0
until [ -s "$D/cc.part" ] || [ $n -ge 100 ]; do sleep 0.02; n=$((n + 1)); done
"$BIN/aj-map" $G --resume -o "$D/cc" > "$TMP/out" 2> "$TMP/err"
second=$?
wait $first
st=$?
ok $([ $second -eq 2 ] && grep -q "being written by process $first" "$TMP/err"; echo $?) \
  "aj-map: a second run on a busy -o exits 2 naming the holder ($second)"
ok $([ $st -eq 0 ] && cmp -s "$D/cc" "$D/cc-ref"; echo $?) \
  "aj-map: the first run finishes with the uninterrupted file"
# (integrated: the default auto balances 200 points in a few tens of ms,
# and the first run would be done before the second starts)
"$BIN/aj-sweep" --points 200 --method integrate --quiet -o "$D/sw" 2> /dev/null &
first=$!
n=0
until [ -s "$D/sw.part" ] || [ $n -ge 100 ]; do sleep 0.02; n=$((n + 1)); done
"$BIN/aj-sweep" --points 200 --method integrate --quiet -o "$D/sw" 2> "$TMP/err"
second=$?
kill $first 2> /dev/null; wait $first
ok $([ $second -eq 2 ] && grep -q "being written by process" "$TMP/err"; echo $?) \
  "aj-sweep: a second run without --resume names the holder too"

# --merge refuses anything after a shard's last row.
{ cat "$D/s2"; printf garbage; } > "$D/junk"
"$BIN/aj-map" --merge -o "$D/m" "$D/s1" "$D/junk" > "$TMP/out" 2> "$TMP/err"
ok $([ $? -eq 2 ] && [ ! -e "$D/m" ] && grep -q 'after its last row' "$TMP/err"; echo $?) \
  "aj-map: --merge refuses text after a shard's last row"
{ cat "$D/s2"; printf '1 2 3\n'; } > "$D/junk"
"$BIN/aj-map" --merge -o "$D/m" "$D/s1" "$D/junk" 2> /dev/null
ok $(( $? != 2 )) "aj-map: --merge refuses a partial row after a shard's last row"

# No failure leaves a temporary behind.
rm -rf "$D"; mkdir "$D"
"$BIN/aj-relax" --max-time 1e-6 -o "$D/out.txt" 2> /dev/null
ok $(( $? != 1 )) "aj-relax: a numerical failure exits 1"
"$BIN/aj-map" --merge -o "$D/m.txt" "$D/missing" 2> /dev/null
ok $(( $? != 1 )) "aj-map --merge: a missing shard exits 1"
echo "not a shard" > "$D/notashard"
"$BIN/aj-map" --merge -o "$D/m.txt" "$D/notashard" 2> /dev/null
ok $(( $? != 2 )) "aj-map --merge: a file that is no shard exits 2"
"$BIN/aj-linear" --inertia 0 -o "$D/l.txt" 2> /dev/null
ok $(( $? != 2 )) "aj-linear: a bad value exits 2"
"$BIN/aj-sim" --periods 10000000 -o "$D/sim.txt" > /dev/null 2>&1 &
pid=$!
n=0
until [ -n "$(find "$D" -name 'sim.txt.tmp*')" ] || [ $n -ge 100 ]; do sleep 0.02; n=$((n + 1)); done
kill -TERM $pid 2> /dev/null; wait $pid
leftovers "$D" && [ ! -e "$D/out.txt" ] && [ ! -e "$D/m.txt" ] && [ ! -e "$D/l.txt" ]
ok $? "no temporary left by the failures above or a killed aj-sim"

# A signal ignored at start (nohup) stays ignored: the run completes.
"$BIN/aj-map" $G -o "$D/cc-ref" 2> /dev/null
nohup "$BIN/aj-map" $G -o "$D/hup" > /dev/null 2>&1 &
pid=$!
n=0
until [ -s "$D/hup.part" ] || [ $n -ge 100 ]; do sleep 0.02; n=$((n + 1)); done
kill -HUP $pid
wait $pid
ok $([ $? -eq 0 ] && cmp -s "$D/hup" "$D/cc-ref"; echo $?) "aj-map under nohup: SIGHUP is ignored"
# ... while a signal not ignored stops it at a row boundary.
$UNIGNORE "$BIN/aj-map" $G -o "$D/hup2" > /dev/null 2>&1 &
pid=$!
n=0
until [ -s "$D/hup2.part" ] || [ $n -ge 100 ]; do sleep 0.02; n=$((n + 1)); done
kill -HUP $pid
wait $pid
ok $(( $? != 129 )) "aj-map: SIGHUP stops a run that does not ignore it"

# Progress on a terminal (script(1) gives the tool one): points, a rate and
# the time left, and the progress line is ended before any warning.
if command -v script > /dev/null; then
  bin=$(cd "$BIN" && pwd)
  script -qc "$bin/aj-map --x mu_m:0.1:10:12 --y freq:10:30:6 -o $D/prog.dat" "$TMP/typescript" \
    > /dev/null 2>&1 < /dev/null
  tr '\r' '\n' < "$TMP/typescript" > "$TMP/lines"
  grep -q 'aj-map: [0-9]*/72 points, .*/s, [0-9]*:[0-9][0-9] left' "$TMP/lines"
  ok $? "progress on a terminal: points done, points per second, time left"
  grep -Eq 'aj-map: [0-9]+/[0-9]+.*aj-map: mu_m' "$TMP/lines"
  ok $(( $? == 0 )) "a warning never shares the progress line"
  grep -q 'aj-map: mu_m = .*: ' "$TMP/lines"
  ok $? "... and the warnings are there"
else
  skip "progress on a terminal" "no script(1)"
  skip "a warning never shares the progress line" "no script(1)"
  skip "... and the warnings are there" "no script(1)"
fi

done_testing
