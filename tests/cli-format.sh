# cli-format.sh: the output formats for other programs.  --json (key-value
# tools) is one valid JSON object holding the tool, its version, every
# header value and every key, numbers as numbers and nan as null, each name
# once; --header-row (table tools) repeats the column names as the first
# uncommented row, and gnuplot then reads the columns by name.
. "$top_srcdir/tests/lib.sh"

if command -v python3 > /dev/null; then
  for cmd in "aj-linear" "aj-linear --inertia 1e-6 --tau 0.02" "aj-relax" "aj-relax --gamma 0.1" "aj-dimless" "aj-dimless --mass 2"; do
    set -- $cmd
    tool=$1; shift
    "$BIN/$tool" "$@" > "$TMP/plain"
    "$BIN/$tool" "$@" --json > "$TMP/json"
    python3 - "$TMP/json" "$TMP/plain" "$tool" > "$TMP/check" 2>&1 <<'PY'
import json, math, sys
pairs = []
obj = json.load(open(sys.argv[1]), object_pairs_hook=lambda kv: pairs.extend(kv) or dict(kv))
names = [k for k, _ in pairs]
assert len(names) == len(set(names)), "a name twice: %s" % names
assert obj["tool"] == sys.argv[3], obj["tool"]
plain, header = {}, {}
for line in open(sys.argv[2]):
    line = line.rstrip("\n")
    if line.startswith("# ") and " = " in line:
        k, v = line[2:].split(" = ", 1)
        if v.endswith(")") and " (" in v:      # an SI input's unit
            v = v[:v.index(" (")]
    elif line and not line.startswith("#"):
        k, v = line.split(" ", 1)
    else:
        continue
    if line.startswith("#"):
        header[k] = v
    else:
        plain[k] = v
for k, v in header.items():
    plain["header_" + k if k in plain else k] = v
for k, v in plain.items():
    assert k in obj, "missing " + k
    try:
        x = float(v)
        if math.isnan(x) or math.isinf(x):
            assert obj[k] is None, (k, obj[k])
        else:
            assert isinstance(obj[k], (int, float)) and obj[k] == x, (k, obj[k], v)
    except ValueError:
        assert obj[k] == v, (k, obj[k], v)
assert set(obj) - set(plain) == {"tool", "version"}, set(obj) - set(plain)
print("ok")
PY
    [ "$(cat "$TMP/check")" = ok ]
    ok $? "$cmd --json: one valid object, every value of the plain output, numbers as numbers"
    sed 's/^/# /' "$TMP/check" | grep -v '^# ok$'
  done
else
  skip "--json is valid JSON" "no python3"
fi
run aj-linear --json --csv
ok $(( status != 2 )) "--json with --csv exits 2"
run aj-linear --json --export ss
ok $(( status != 2 )) "--json with --export exits 2"

# --header-row
run aj-bode --fmin 1 --fmax 10 --points 4 --header-row
grep -v '^#' "$TMP/out" | head -n 1 > "$TMP/first"
grep '^#' "$TMP/out" | tail -n 1 | sed 's/^# //' > "$TMP/names"
cmp -s "$TMP/first" "$TMP/names" && [ "$(grep -vc '^#' "$TMP/out")" -eq 5 ]
ok $? "aj-bode --header-row: the names as the first row, the '#' names line kept"
for cmd in "aj-sim --periods 1 --samples-per-period 8" "aj-sweep --points 2 --quiet" \
           "aj-map --x eta_p:1:10:2 --y freq:1:2:2 --quiet"; do
  set -- $cmd
  tool=$1; shift
  "$BIN/$tool" "$@" > "$TMP/plain" 2> /dev/null
  "$BIN/$tool" "$@" --header-row > "$TMP/hr" 2> /dev/null
  names=$(grep '^# ' "$TMP/plain" | tail -n 1 | sed 's/^# //')
  # the same file but for the one row and the header's own record of nothing
  [ "$(grep -v '^#' "$TMP/hr" | head -n 1)" = "$names" ] \
    && diff <(grep -v '^#' "$TMP/plain") <(grep -v '^#' "$TMP/hr" | tail -n +2) > /dev/null
  ok $? "$tool --header-row: the names row, then the same rows"
done
run aj-bode --header-row --csv
ok $(( status != 2 )) "--header-row with --csv exits 2"
run aj-map --x eta_p:1:10:2 --y freq:1:2:2 --header-row --shard 1/2
ok $(( status != 2 )) "aj-map --header-row with --shard exits 2"

# One '# units:' line above the column names: a known unit for every
# column (tables) or key (key-value tools), in their order.
for cmd in "aj-linear" "aj-linear --tau 2" "aj-relax --tau 2" "aj-dimless" "aj-bode --points 2" \
           "aj-sim --periods 1 --samples-per-period 2 --tau 1" "aj-sweep --points 1 --quiet --tau 3" \
           "aj-map --x eta_a:1:2:1 --y freq:1:2:1 --quiet --tau 2 --metric p2p,bias,amp1,phase1,thd,ext,fl,nl_ratio,relax,lin_p2p,rho,regime,floquet,periods,evals,wn,zeta,dc_gain,bandwidth,resonance_freq,resonance_peak,overshoot,settling_time"; do
  set -- $cmd
  tool=$1; shift
  "$BIN/$tool" "$@" > "$TMP/u" 2> /dev/null
  grep '^# units: ' "$TMP/u" | sed 's/^# units: //' | tr ' ' '\n' > "$TMP/units"
  sed 's/=.*//' "$TMP/units" > "$TMP/unames"
  if grep -q '^# key value$' "$TMP/u"; then
    grep -v '^#' "$TMP/u" | awk '{ print $1 }' > "$TMP/names"
  else
    grep '^#' "$TMP/u" | tail -n 1 | sed 's/^# //' | tr ' ' '\n' > "$TMP/names"
    # the units line is the one just above the names
    [ "$(grep '^#' "$TMP/u" | tail -n 2 | head -n 1 | cut -c1-9)" = "# units: " ] || echo bad >> "$TMP/units"
  fi
  cmp -s "$TMP/unames" "$TMP/names" && ! grep -q '=?$\|^bad$' "$TMP/units"
  ok $? "$cmd: the '# units:' line gives a unit for every column or key"
done

if [ -n "${GNUPLOT:-}" ] && command -v "$GNUPLOT" > /dev/null; then
  "$BIN/aj-bode" --fmin 1 --fmax 100 --points 5 --header-row > "$TMP/b.dat"
  (cd "$TMP" && "$GNUPLOT" -e "set table 'tab.txt'; plot 'b.dat' using \"freq\":\"phase_deg\" with lines" 2> "$TMP/gp-err")
  awk '!/^#/ && NF >= 2 { print $1, $2 }' "$TMP/tab.txt" > "$TMP/gp"
  grep -v '^#' "$TMP/b.dat" | tail -n +2 | awk '{ print $1, $4 }' > "$TMP/want"
  # gnuplot's table prints 6 significant digits
  paste "$TMP/gp" "$TMP/want" | awk '{ if ($1 - $3 > 1e-5 * $3 || $3 - $1 > 1e-5 * $3 || $2 - $4 > 1e-3 || $4 - $2 > 1e-3) bad = 1; n++ }
    END { exit bad || n != 5 }'
  ok $? "gnuplot plots 'using \"freq\":\"phase_deg\"' from a --header-row file"
else
  skip "gnuplot reads columns by name" "gnuplot not found"
fi

done_testing
