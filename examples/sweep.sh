#!/bin/sh
# sweep.sh: the data and the plot of sweep.gp, the toolkit's central check:
# nonlinear steady-state amplitude and phase (points, aj-sweep) over the
# linear prediction (lines, aj-bode), for a small and a large activation
# amplitude, symmetric (mu_m = 1) and asymmetric (mu_m = 10) at fixed
# capacity eta_eff = 1000.
#   examples/sweep.sh [DIR]      writes DIR/*.dat and DIR/sweep.png (DIR: .)
# Set AJ_BIN to the directory of the tools when they are not on PATH.
set -eu
dir=${1:-.}
bin=${AJ_BIN:+$AJ_BIN/}
here=$(dirname "$0")
mkdir -p "$dir"
range="--fmin 0.01 --fmax 100"
for mu in 1 10; do
  "${bin}aj-bode" $range --points 400 --mu-m $mu --eta-eff 1000 -o "$dir/bode-mu$mu.dat"
  for a in 0.05 1; do
    "${bin}aj-sweep" $range --points 41 --quiet --mu-m $mu --eta-eff 1000 --amplitude $a \
      -o "$dir/sweep-mu$mu-a$a.dat"
  done
done
if command -v gnuplot > /dev/null; then
  gnuplot -e "dir='$dir'; outfile='$dir/sweep.png'" "$here/sweep.gp"
fi
