# cli-linear.sh: aj-linear's keys against the closed forms of asymjoint(7)
# section 4, computed here with awk, and the worked example of section 9.
. "$top_srcdir/tests/lib.sh"

run aj-linear
ok $status "default run"
out="$TMP/out"
for k in theta_star_deg k c b_fl b_ext pole1_re pole1_im pole2_re pole2_im wn zeta \
         dc_gain bandwidth resonance_freq resonance_peak rho_db regime; do
  [ -n "$(key "$out" $k)" ]
  ok $? "key $k present"
done
close "$(key "$out" k)" 2002 1e-12; ok $? "k = 2002"
close "$(key "$out" c)" 3 1e-12; ok $? "c = 3"
close "$(key "$out" b_fl)" -500 1e-12; ok $? "b_fl = -500"
close "$(key "$out" b_ext)" 500 1e-12; ok $? "b_ext = 500"
close "$(key "$out" pole1_im)" 140.6947 5e-7; ok $? "pole1 = -15 + 140.6947 j"
close "$(key "$out" wn)" 141.4920 5e-7; ok $? "wn"
close "$(key "$out" zeta)" 0.106013 5e-6; ok $? "zeta"
close "$(key "$out" theta_star_deg)" 90 1e-12; ok $? "theta* = theta_rest"
[ "$(key "$out" regime)" = 1 ] && [ "$(key "$out" regime_name)" = pass-through ]
ok $? "regime I, pass-through"
tail -n +1 "$out" | grep -q '^# mu_m = 1$'
ok $? "the header records the parameters"

# Closed forms at a high-entropy point.
run aj-linear --eta-fl 713.2 --eta-ext 391.7 --eta-p 3.9 --gamma 0.37 --mu-j 1.3 \
    --mu-m 2.9 --lmin-fl 0.41 --lmin-ext 0.63 --inertia 0.27
want=$(awk 'BEGIN { printf "%.17g", 3.9 + 0.37 + 1.3 * (713.2 + 2.9 * 391.7) }')
close "$(key "$TMP/out" k)" "$want" 1e-10; ok $? "k closed form"
want=$(awk 'BEGIN { k = 3.9 + 0.37 + 1.3 * (713.2 + 2.9 * 391.7); c = 1 + 1.3 * 3.9;
                    printf "%.17g", c / (2 * sqrt(k * 0.27)) }')
close "$(key "$TMP/out" zeta)" "$want" 1e-10; ok $? "zeta closed form"
want=$(awk 'BEGIN { printf "%.17g", ((1.3*2.9*391.7*0.37) + 1.3*713.2*0.59) / 2 / (3.9 + 0.37 + 1.3 * (713.2 + 2.9 * 391.7)) }')
close "$(key "$TMP/out" dc_gain)" "$want" 1e-6; ok $? "dc_gain = (b_ext - b_fl)/(2k)"

# eta_eff re-derives both ratios from mu_m, whatever the option order.
run aj-linear --eta-eff 1000 --mu-m 3
close "$(key "$TMP/out" k)" "$(awk 'BEGIN { e = 2000/4; print 2 + e + 3 * e }')" 1e-12
ok $? "--eta-eff before --mu-m"

# --gravity printed: theta* moves off theta_rest and is an equilibrium.
run aj-linear --gravity printed --gamma 130
ts=$(key "$TMP/out" theta_star_deg)
awk -v t="$ts" 'BEGIN { exit !(t < 90 - 0.1) }'; ok $? "printed gravity: theta* = $ts deg, below 90"
# T(theta*) by hand: excursion geometry, zero activation, gamma sin(theta).
res=$(awk -v t="$ts" 'BEGIN { pi = atan2(0, -1); th = t * pi / 180;
  c = cos(th); s = sin(th);
  T = (1000 * c) * s + (-1000 * c) * (-s) - (th - pi / 2) - 130 * s;
  print (T < 0 ? -T : T) }')
awk -v r="$res" 'BEGIN { exit !(r < 1e-6) }'; ok $? "T(theta*) = 0 by hand (|T| = $res)"

# Gated muscles at rest have no linear gain: rho nan, regime 0.
run aj-linear --gating activation
[ "$(key "$TMP/out" rho_db)" = nan ] && [ "$(key "$TMP/out" regime)" = 0 ]
ok $? "gated at rest: rho nan, regime 0 (undefined)"

# No equilibrium is a numerical failure: exit 1, a message.
run aj-linear --mu-j 0 --eta-p 0 --gamma 0
ok $(( status != 1 || $(wc -c < "$TMP/out") )) "no equilibrium: exit 1, no output"

run aj-linear --csv
head -n 1 "$TMP/out" | grep -q '^key,value$' && grep -q '^k,2002$' "$TMP/out"
ok $? "--csv"
# Beyond double range (4 k J overflows): inf and nan keys, exit 0, and a
# warning naming them; none at the defaults or without a drive.
run aj-linear --inertia 1e305
ok $(( status || $(key "$TMP/out" pole1_im | grep -c '^inf$') != 1 )) "--inertia 1e305: pole1_im inf, exit 0"
grep -q "^aj-linear: warning: .* pole1_im pole2_im bandwidth mag phase_deg lin_p2p_deg rho_db not finite$" "$TMP/err"
ok $? "--inertia 1e305: a warning names the keys that are not finite"
run aj-linear --inertia 1e-310
grep -q "warning: .* pole2_re wn not finite$" "$TMP/err"
ok $(( $? || status )) "--inertia 1e-310: pole2_re and wn named"
for args in "" "--amplitude 0" "--mu-j 0"; do
  # shellcheck disable=SC2086
  run aj-linear $args
  ok $(( status || $(wc -c < "$TMP/err") )) "aj-linear $args: no warning"
done
done_testing
