#!/bin/sh
# frc.sh: the data and the plot of frc.gp, the branch diagram of the
# default joint at activation amplitude a = 1 over f = 1..40: every branch
# of periodic orbits (aj-sweep --continue; stable solid, unstable dashed,
# folds, branch points and period doubling marked, the period-2 branches
# from the period doublings in their own colour) and a slow sweep up and
# down (aj-sweep --sweep up|down, points), whose jumps show the hysteresis
# the branches explain.
#   examples/frc.sh [DIR]      writes DIR/*.dat and DIR/frc.png (DIR: .)
# Set AJ_BIN to the directory of the tools when they are not on PATH.
set -eu
dir=${1:-.}
bin=${AJ_BIN:+$AJ_BIN/}
here=$(dirname "$0")
mkdir -p "$dir"
range="--fmin 1 --fmax 40"
"${bin}aj-sweep" $range --continue --max-step 0.02 --accuracy 1e-4 --quiet -o "$dir/frc.dat"
for way in up down; do
  # a point the jump carries out of the joint's range fails: its reason goes to the log
  "${bin}aj-sweep" $range --points 400 --sweep $way --accuracy 1e-4 --quiet -o "$dir/sweep-$way.dat" \
    2> "$dir/sweep-$way.log"
done
# the period-2 branches' numbers, from their comments
p2=$(awk '/^# branch = .*period 2T/ { printf " %s", $4 } END { printf " " }' "$dir/frc.dat")
if command -v gnuplot > /dev/null; then
  gnuplot -e "dir='$dir'; outfile='$dir/frc.png'; period2='$p2'" "$here/frc.gp"
fi
