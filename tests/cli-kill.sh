# cli-kill.sh: a run killed at random moments, again and again, and
# resumed each time, ends byte for byte as an uninterrupted run: a 30 x 30
# aj-map and an aj-sweep, 5 cycles each of SIGKILL, SIGTERM and SIGINT at
# random times, the first one before any row is out.
. "$top_srcdir/tests/lib.sh"

MAP="--x mu_m:0.1:10:30 --y freq:0.01:100:30 --quiet"
# the sweep integrates: auto's harmonic balance ends it in 0.1 s, before
# most signals would land
SWEEP="--points 150 --quiet --method integrate"
# The moments are drawn from a seed printed here, so a failure can be
# replayed with AJ_KILL_SEED.
seed=${AJ_KILL_SEED:-$(date +%s)}
diag "seed $seed"

"$BIN/aj-map" $MAP -o "$TMP/map-ref" 2> /dev/null
ok $? "reference map"
"$BIN/aj-sweep" $SWEEP -o "$TMP/sweep-ref" 2> /dev/null
ok $? "reference sweep"

# Delays in seconds: the first right after the header is written, before
# the first row can finish; the rest anywhere in the first 1.5 s of a run.
delays=$(awk -v s="$seed" 'BEGIN { srand (s); printf "0"; for (i = 1; i < 5; i++) printf " %.2f", rand () * 1.5 }')
sigs="KILL TERM INT KILL TERM"

for tool in aj-map aj-sweep; do
  case $tool in aj-map) args=$MAP ;; aj-sweep) args=$SWEEP ;; esac
  out="$TMP/$tool.dat"
  rm -f "$out" "$out.part"
  bad=0 i=0
  for d in $delays; do
    i=$((i + 1))
    sig=$(echo $sigs | cut -d' ' -f$i)
    $UNIGNORE "$BIN/$tool" $args --resume -o "$out" 2> /dev/null &
    pid=$!
    if [ $i -eq 1 ]; then
      # the first kill lands once the header is out, before any row
      n=0
      until [ -s "$out.part" ] || [ $n -ge 500 ]; do sleep 0.01; n=$((n + 1)); done
    fi
    sleep "$d"
    kill -"$sig" $pid 2> /dev/null
    wait $pid
    st=$?
    # 0: it finished before the signal; otherwise it died of the signal
    case $sig in KILL) want=137 ;; TERM) want=143 ;; INT) want=130 ;; esac
    [ $st -eq 0 ] || [ $st -eq $want ] || { bad=1; diag "$tool: SIG$sig after $d s: exit $st"; }
    [ $st -eq 0 ] && break
  done
  ok $bad "$tool: each kill ends the run with its signal"
  "$BIN/$tool" $args --resume -o "$out" 2> /dev/null
  ok $? "$tool: the last --resume finishes the run"
  cmp -s "$out" "$TMP/${tool#aj-}-ref"
  ok $? "$tool: after 5 kills and resumes the file equals the uninterrupted one byte for byte"
  ok $([ ! -e "$out.part" ]; echo $?) "$tool: no FILE.part left"
done

done_testing
