# gnuplot 5.4 has no parametric spline: fit x(t) and y(t) as two `smooth csplines`
# through (t, x) and (t, y), then plot one against the other.
# Usage: gnuplot -e "infile='IN.csv'; outfile='OUT.png'" gnuplot_spline.gp
set datafile separator ","
set terminal pngcairo size 1600,1200
set output outfile
set table $X
plot infile using 0:1 every ::1 smooth csplines
unset table
set table $Y
plot infile using 0:2 every ::1 smooth csplines
unset table
unset border; unset xtics; unset ytics; unset key
set size ratio -1
# Join the two tables: column 2 of each, line by line.
set print $XY
do for [i=1:|$X|] { if (strlen($X[i]) > 0 && $X[i][1:1] ne "#") { print sprintf("%s,%s", word($X[i], 2), word($Y[i], 2)) } }
unset print
plot $XY using 1:2 with lines lw 3 lc rgb "#0072b2", \
     infile using 1:2 every ::1 with points pt 7 ps 1.5 lc rgb "#0072b2"
