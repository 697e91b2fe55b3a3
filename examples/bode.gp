# bode.gp: Bode plot (magnitude in dB, phase in degrees, over log frequency)
# of aj-bode output.
#   aj-bode > bode.dat && gnuplot -e "datafile='bode.dat'; outfile='bode.png'" bode.gp
# Without outfile it draws on the screen and waits for a key.
if (!exists("datafile")) datafile = 'bode.dat'
if (exists("outfile")) {
  set terminal pngcairo size 900,700 enhanced font ",10"
  set output outfile
}
set multiplot layout 2,1 title "Linearised joint: frequency response (aj-bode)"
set logscale x
set autoscale xfix
set format x "10^{%L}"
set grid xtics ytics mxtics
set key off
set lmargin 10
set ylabel "|theta_1| / a  [dB re 1 rad]"
unset xlabel
plot datafile using 1:3 with lines lw 2 lc rgb "#1f77b4"
set ylabel "phase  [deg]"
set xlabel "f  [cycles per unit time]"
plot datafile using 1:4 with lines lw 2 lc rgb "#d62728"
unset multiplot
if (!exists("outfile")) pause -1 "press return"
