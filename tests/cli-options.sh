# cli-options.sh: every option of every tool, as its --help lists them,
# refuses at least one bad value: exit 2, one line on stderr that starts
# with the tool's name and names the option, nothing on stdout.  An option
# of --help with no entry in the table below fails the test, so a new
# option cannot go untested.
. "$top_srcdir/tests/lib.sh"

# OPTION BAD-ARGUMENTS (TOOL:OPTION overrides OPTION for one tool).  Flags
# get an argument they do not take; an option that needs a value gets none
# at the end of the line ("--x" alone).
TABLE='
--help=1
--version=1
--output
--csv=yes
--quiet=1
--strict=1
--resume=1
--json=1
--header-row=1
--steady=1
--opts=1
--merge=1
--params /nonexistent/aj-params
--params-out
--eta-a -5
--eta-fl nan
--eta-ext inf
--eta-eff -3
--eta-p -1
--mu-j -1
--mu-m 0
--gamma -0.1
--inertia 0
--lmin 1
--lmin-fl -0.1
--lmin-ext 1.5
--theta-rest nan
--amplitude -1
--freq 0
--phase inf
--op-fl nan
--op-ext x
--pass-db nan
--stop-db 0
--geometry curved
--gating Activation
--gravity none
--muscle-force push
--joint-range 90:10
--stop-stiffness 0
--stop-damping -1
--drive sine
--tau 0
--stepper euler
--rtol 1
--atol -1
--accuracy 0
--max-periods 0
--steady-tol 0
--harmonics 0
--method newton
--spin-limit 0
--theta-dev 0
--criterion last
--max-time 0
--fmin 0
--fmax -1
--points 1.5
--sweep sideways
--continue --sweep up
--over foo:1:2
--branch-switch maybe
--max-step 0
--input both
--export matlab
--periods 0
--duration 0
--samples-per-period 0
--samples 0 --drive step
--theta0 nan
--omega0 1x
--x bogus:1:2:3
--y eta_p:1:2
--metric p2p,,bias
--threads -1
--start middle
--shard 0/3
aj-dimless:--gravity -9.81
--mass 0
--length -1
--kappa-p -1
--beta-p 0
--kappa-max -1
--kappa-max-fl nan
--kappa-max-ext inf
--beta-max 0
--beta-max-fl -1
--beta-max-ext x
--f-max 0
--f-max-fl -1
--f-max-ext 1e999
--l0 0
--l0-fl -1
--l0-ext nan
--l-min -1
--l-min-fl 1
--l-min-ext 0.2
--moment 0
--mu-j-basis both
'

lookup () {   # lookup TOOL OPTION: the bad arguments, or nothing
  line=$(printf '%s\n' "$TABLE" | awk -v t="$1:$2" -v o="$2" '
    { key = $1; sub(/=.*/, "", key) }
    key == t { sub(/^[^ =]*:/, ""); print; found = 1; exit }
    key == o && !own { own = $0 }
    END { if (!found && own != "") print own }')
  printf '%s' "$line"
}

for tool in aj-linear aj-bode aj-sim aj-sweep aj-relax aj-map aj-dimless; do
  need=""
  [ $tool = aj-map ] && need="--x eta_p:1:2:2 --y freq:1:2:2"
  "$BIN/$tool" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u > "$TMP/opts"
  missing=""
  while read -r opt; do
    args=$(lookup $tool "$opt")
    if [ -z "$args" ]; then missing="$missing $opt"; continue; fi
    # shellcheck disable=SC2086  # the arguments are meant to split
    "$BIN/$tool" $need $args > "$TMP/out" 2> "$TMP/err" < /dev/null
    st=$?
    optname=${opt#--}
    [ $st = 2 ] && [ ! -s "$TMP/out" ] && [ "$(wc -l < "$TMP/err")" = 1 ] \
      && grep -q "^$tool: " "$TMP/err" && grep -q -e "$optname" "$TMP/err"
    ok $? "$tool $args: exit 2, one line naming $opt (exit $st: $(head -c 160 "$TMP/err"))"
  done < "$TMP/opts"
  [ -z "$missing" ]
  ok $? "$tool: every option of --help has a bad value in the table${missing:+ (missing:$missing)}"
done

# An option a tool does not use is refused, not recorded: exit 2, one line
# "unrecognized option", nothing on stdout, and --help does not list it.
while read -r tool opt value; do
  "$BIN/$tool" $opt $value > "$TMP/out" 2> "$TMP/err" < /dev/null
  st=$?
  [ $st = 2 ] && [ ! -s "$TMP/out" ] && [ "$(wc -l < "$TMP/err")" = 1 ] \
    && grep -q -e "unrecognized option '$opt'" "$TMP/err" \
    && ! "$BIN/$tool" --help | grep -q -e "$opt\\b"
  ok $? "$tool $opt $value: refused, exit 2, not in --help (exit $st: $(head -c 160 "$TMP/err"))"
done <<'EOT'
aj-bode --freq 7
aj-bode --phase 10
aj-bode --quiet
aj-bode --strict
aj-bode --stepper rk4
aj-linear --phase 10
aj-linear --quiet
aj-linear --harmonics 3
aj-sweep --freq 2
aj-sim --pass-db -4
aj-sim --stop-db -30
aj-sim --strict
aj-relax --amplitude 0.3
aj-relax --harmonics 3
aj-relax --drive flexor
aj-relax --freq 2
aj-relax --phase 10
aj-relax --max-periods 9
aj-relax --steady-tol 1e-3
aj-relax --pass-db -4
aj-relax --stop-db -30
aj-relax --strict
aj-relax --method shooting
aj-relax --spin-limit 90
aj-bode --spin-limit 90
EOT
done_testing
