# cli-relax.sh: aj-relax's keys, the worked example of asymjoint(7) section 9, criteria, the
# muscles on request, the never-relaxed path, bad input.
. "$top_srcdir/tests/lib.sh"

run aj-relax
ok $status "default run"
close "$(key "$TMP/out" tau_relax)" 0.52878 1e-5; ok $? "tau_relax 0.52878"
close "$(key "$TMP/out" tau_lin)" 0.52229 1e-5; ok $? "tau_lin 0.52229"
[ "$(key "$TMP/out" damping)" = over ]; ok $? "damping over"
grep -q '^# mu_j = 0$' "$TMP/out"; ok $? "the passive joint: mu_j 0 in the header"

# tau_lin for J -> 0 is c/k = 1/(eta_p + gamma) = 1/4.27 here.
run aj-relax --inertia 1e-6 --eta-p 3.9 --gamma 0.37 --theta-dev 0.1
close "$(key "$TMP/out" tau_lin)" "$(awk 'BEGIN { print 1 / 4.27 }')" 1e-5; ok $? "tau_lin -> c/k"
close "$(key "$TMP/out" tau_relax)" "$(awk 'BEGIN { print 1 / 4.27 }')" 1e-4; ok $? "tau_relax -> c/k"

run aj-relax --inertia 3 --eta-p 20
first=$(key "$TMP/out" tau_relax)
[ "$(key "$TMP/out" damping)" = under ]; ok $? "J 3, eta_p 20: underdamped"
run aj-relax --inertia 3 --eta-p 20 --criterion settle
settle=$(key "$TMP/out" tau_relax)
awk -v s="$settle" -v f="$first" 'BEGIN { exit !(s > f) }'; ok $? "settle ($settle) > first ($first)"

run aj-relax --mu-j 1
[ "$(key "$TMP/out" k)" = 2002 ]; ok $? "--mu-j 1 brings the muscles in: k = 2002"

run aj-relax --max-time 0.1
ok $(( status != 1 || $(grep -c 'never relaxed' "$TMP/err") != 1 || $(wc -c < "$TMP/out") )) \
  "never relaxed: exit 1, said so, no output"

run aj-relax --theta-dev -30
close "$(key "$TMP/out" tau_relax)" 0.52878 1e-5; ok $? "flexion release of the symmetric joint"

for args in "--theta-dev 0" "--theta-dev x" "--criterion last" "--max-time 0" "--max-time inf" "--inertia 0"; do
  # shellcheck disable=SC2086
  run aj-relax $args
  ok $(( status != 2 || $(wc -l < "$TMP/err") != 1 || $(wc -c < "$TMP/out") )) \
    "aj-relax $args: exit 2, one line, no output"
done
done_testing
