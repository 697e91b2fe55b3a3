#!/bin/sh
# bench/run.sh: the cost of periodic steady states, for each method side by
# side, on fixed workloads (make bench; not part of make check).
#   bench/run.sh            AJ_BIN: the tools' directory; N: grid side (100);
#                           METHODS: which methods (integrate shooting auto hb);
#                           WORKLOADS: which workloads (fig3b fig3d fig4a sweep40
#                           branches threads memory)
# For each workload and method it prints wall time (the best of 3 runs),
# points per second, ODE right-hand-side evaluations and periods per point,
# and the largest p2p error against a tight-tolerance run (rtol 1e-12) of
# the same points, and how many points are off by more than 1e-3 deg.
# Near resonance with weak passive stiffness the joint has coexisting
# attractors (one folded past full flexion), and two tolerances can
# settle on different ones: such points (bias differing by more than
# 1 deg) are counted as "other", not as errors; failed counts points with
# no steady state (nan) in either run.  Methods: plain integration from
# rest (the baseline), integration from the linear orbit, shooting, auto
# (the default) and harmonic balance (hb, which integrates nothing: its
# evals are torque evaluations, its periods 0).  ACC is the accuracy
# asked (1e-3 deg, the targets').  Then: two threads against one, and the
# peak memory of a 1000 x 1000 map.
set -eu
bin=${AJ_BIN:+$AJ_BIN/}
# A user runs the installed tools.  In a build tree bin/aj-* are libtool's
# wrapper scripts, which start a shell and set the library path at every
# call (about 50 ms, a quarter of the branch diagram's target): the
# binaries they wrap are timed instead, on the tree's library, as an
# installed tool runs on the installed one.
if [ -n "$bin" ] && [ -x "${bin}.libs/aj-map" ] && [ -d "${bin}../lib/.libs" ]; then
  LD_LIBRARY_PATH=$(cd "${bin}../lib/.libs" && pwd)${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
  export LD_LIBRARY_PATH
  bin=${bin}.libs/
fi
N=${N:-100}
ACC=${ACC:-1e-3}
METHODS=${METHODS:-integrate shooting auto hb}   # a subset: METHODS=hb bench/run.sh
WORKLOADS=${WORKLOADS:-fig3b fig3d fig4a sweep40 branches threads memory}
wanted () { case " $WORKLOADS " in *" $1 "*) return 0;; esac; return 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/aj-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
now () { date +%s.%N; }
# The best wall time of 3 runs of a command (its stderr dropped; the
# output is the last run's, and every run writes the same); a failed run
# fails the caller's assignment, and so the benchmark (set -e does not
# reach inside a command substitution under bash, make's shell).  One run
# straight after a reference run, which keeps both cores busy for up to a
# minute, came out 15-30 % slower on a VM than the same command alone:
# the best of 3 measures the command, not what ran before it.
best_of_3 () {
  best=
  for _ in 1 2 3; do
    t0=$(now)
    "$@" 2> /dev/null || exit 1
    t1=$(now)
    best=$(echo "$t1 - $t0" | bc | awk -v b="$best" '{ print (b == "" || $1 < b) ? $1 : b }')
  done
  echo "$best"
}

echo "# asymjoint benchmark: $(nproc) cores, $(uname -m), N = $N, accuracy $ACC deg, every other setting the default a user gets"
echo "# $(${bin}aj-map --version)"
# which LAPACK (and so which BLAS variant) the large LU factorisations use
# (the library loads LAPACKE when it first needs it; config.h says whether
# the build has it)
config=${AJ_BIN:+$AJ_BIN/../}config.h
lapack=$(/sbin/ldconfig -p 2> /dev/null | awk '$1 == "liblapack.so.3" { print $NF; exit }')
if grep -q '^#define HAVE_LAPACKE 1' "$config" 2> /dev/null && [ -n "$lapack" ]; then
  echo "# LU from 40 rows: LAPACK, $(readlink -f "$lapack")"
else
  echo "# LU from 40 rows: GSL (no LAPACKE in the build, or no LAPACK on the machine)"
fi
# the tolerance of each method's own reference run is rtol 1e-12 (hb: the
# accuracy 1e-12 rad through the same option)
printf '%-8s %-20s %7s %9s %9s %10s %11s %8s %6s %6s\n' workload method wall_s points/s evals/pt periods/pt max_err_deg over_1e-3 other failed

workload () {   # NAME then aj-map axes and options
  name=$1; shift
  wanted "$name" || return 0
  for m in "integrate rest" "integrate orbit" "shooting orbit" "auto orbit" "hb orbit"; do
    method=${m% *} start=${m#* }
    case " $METHODS " in *" $method "*) ;; *) continue;; esac
    # the reference: the same method and start at rtol 1e-12 (where orbits
    # coexist, a method's error is measured against its own attractor);
    # harmonic balance's is shooting's (at 1e-12 rad an unevenly clipped
    # drive needs more harmonics than HB allows, and every point would fail)
    ref=$method; [ "$method" = hb ] && ref=shooting
    "${bin}aj-map" --quiet "$@" --metric p2p,bias --method "$ref" --start "$start" \
      --rtol 1e-12 --atol 1e-15 -o "$tmp/ref" 2> /dev/null
    t=$(best_of_3 "${bin}aj-map" --quiet "$@" --metric p2p,evals,periods,bias --method "$method" \
      --start "$start" --accuracy "$ACC" -o "$tmp/run")
    grep -v '^#' "$tmp/ref" | grep . > "$tmp/ref.rows"
    grep -v '^#' "$tmp/run" | grep . > "$tmp/run.rows"
    paste "$tmp/run.rows" "$tmp/ref.rows" | awk -v name="$name" -v m="$method from $start" -v t="$t" '
      # run: x y p2p evals periods bias; ref: x y p2p bias
      { n++
        if ($3 == "nan" || $9 == "nan") failed++
        else
          { b = $6 - $10; if (b < 0) b = -b
            if (b > 1) other++          # the runs settled on different attractors
            else { d = $3 - $9; if (d < 0) d = -d; if (d > err) err = d; if (d > 1e-3) over++ } }
        if ($4 != "nan") { e += $4; p += $5; k++ } }
      END { printf "%-8s %-20s %7.2f %9.0f %9.0f %10.2f %11.2g %8d %6d %6d\n", name, m, t, n / t, e / k, p / k, err, over, other, failed }'
  done
}

workload fig3b --x eta_a:1:1e4:$N --y eta_p:1e-2:1e3:$N --freq 1
workload fig3d --x eta_p:1e-2:1e3:$N --y freq:1e-2:1e2:$N --eta-a 1000
workload fig4a --x mu_m:1e-2:1e2:$N --y freq:1e-2:1e2:$N --eta-eff 1000

# A 40-point frequency sweep (aj-sweep), default parameters.
if wanted sweep40; then
for method in $METHODS; do
  ref=$method; [ "$method" = hb ] && ref=shooting
  "${bin}aj-sweep" --quiet --points 40 --method $ref --rtol 1e-12 --atol 1e-15 \
    -o "$tmp/sref" 2> /dev/null
  t=$(best_of_3 "${bin}aj-sweep" --quiet --points 40 --method $method --accuracy "$ACC" -o "$tmp/srun")
  paste "$tmp/srun" "$tmp/sref" | awk -v m="$method" -v t="$t" '
    !/^#/ { n++; d = $2 - $22; if (d < 0) d = -d; if (d > err) err = d; if (d > 1e-3) over++; p += $18 }
    END { printf "%-8s %-20s %7.2f %9.0f %9s %10.2f %11.2g %8d %6d %6d\n", "sweep40", m, t, n / t, "-", p / n, err, over, 0, 0 }'
done
fi

# The branch diagram (aj-sweep --continue) of the default joint at a = 1
# over f 1..40, every branch and event: the best wall time of 3, its rows
# and events, and how far its events lie from a run at --accuracy 1e-8
# (relative in f).
if wanted branches; then
  "${bin}aj-sweep" --quiet --continue --fmin 1 --fmax 40 --accuracy 1e-8 -o "$tmp/bref" 2> /dev/null
  best=$(best_of_3 "${bin}aj-sweep" --quiet --continue --fmin 1 --fmax 40 --accuracy "$ACC" -o "$tmp/brun")
  ev () { grep -v '^#' "$1" | awk 'NF && $NF != "-" { print $NF, $1 }'; }
  ev "$tmp/brun" > "$tmp/bev"
  ev "$tmp/bref" > "$tmp/bevref"
  paste "$tmp/bev" "$tmp/bevref" | awk -v t="$best" -v rows="$(grep -v '^#' "$tmp/brun" | grep -c .)" \
    -v branches="$(grep -c '^# branch = ' "$tmp/brun")" '
    { list = list " " $1 " " $2; d = ($2 - $4) / $4; if (d < 0) d = -d; if (d > worst) worst = d
      if ($1 != $3) bad = 1 }
    END { printf "# branches: a = 1, f 1..40: %.3f s (best of 3), %d branches, %d rows, events%s; event f within %.2g of --accuracy 1e-8'"'"'s%s\n",
                 t, branches, rows, list, worst, bad ? " (the events differ)" : "" }'
fi

# Threads: the same map on one and on two threads (each the best of 3).
if wanted threads; then
for t in 1 2; do
  w=$(best_of_3 "${bin}aj-map" --quiet --x eta_a:1:1e4:$N --y eta_p:1e-2:1e3:$N --accuracy "$ACC" \
    --threads $t -o "$tmp/threads.dat")
  echo "$t $w"
done | awk '{ w[$1] = $2 } END { printf "# threads: fig3b on 1 thread %.2f s, on 2 threads %.2f s: speed-up %.2fx\n", w[1], w[2], w[1] / w[2] }'
fi

# Memory: a 1000 x 1000 map (linear metric, so it finishes in a minute).
if wanted memory && [ -x /usr/bin/time ]; then
  /usr/bin/time -f "%M" -o "$tmp/rss" "${bin}aj-map" --quiet --x eta_a:1:1e4:1000 \
    --y eta_p:1e-2:1e3:1000 --metric lin_p2p -o "$tmp/memory.dat"
  echo "# peak memory of a 1000 x 1000 aj-map: $(awk '{ printf "%.1f MB", $1 / 1024 }' "$tmp/rss")"
fi
