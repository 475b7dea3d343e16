# Shared style of every figure. Scripts are called as
#   gnuplot -c <figure>.gp <input.csv> <output.png> <title label, e.g. the test> [more...]
# and find columns by name, never by position. The caller sets csv, out, label (and args) before
# loading this file, because load hides the ARGn of the caller.
set datafile separator comma
set terminal pngcairo size 1000,700 enhanced font "Sans,12" linewidth 1.5
set output out
set grid lc rgb "#dddddd"
set autoscale xfix
set format y "%g"
set key top right box opaque spacing 1.3
set style line 1 lc rgb "#1f77b4" lw 2
set style line 2 lc rgb "#d62728" lw 2
set style line 3 lc rgb "#2ca02c" lw 2
set style line 4 lc rgb "#444444" lw 1.5 dt 2
set style line 5 lc rgb "#ff7f0e" lw 2
set style line 6 lc rgb "#9467bd" lw 2
set style line 9 lc rgb "#999999" lw 6
