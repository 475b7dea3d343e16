# The comparison's time traces (ictl_arena's arena_trace_<scene>.csv: t, then five columns per
# run, <controller>_<tuning>_{pos,ang,force,uT,rate}). ARG4: "step" (position and orientation
# error, max |u_i| / T_i) or "impact" (normal force, max |u_i| / T_i, largest |du_i| / 1 ms).
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3; kind = ARG4
load dir."/common.gp"
set terminal pngcairo size 1100,1150 enhanced font "Sans,11" linewidth 1.3
set output out
names = system("head -1 '".csv."' | tr ',' '\\n' | awk 'NR > 1 && NR % 5 == 2' | sed 's/_pos$//' | tr '\\n' ' '")
n = words(names)
set key outside right top noenhanced box opaque spacing 1.1
set multiplot layout 3, 1 title label
# Library laws solid, baselines dashed (defaults) or dotted (matched).
style(i) = strstrt(word(names, i + 1), "ss_") == 1 || strstrt(word(names, i + 1), "ai_") == 1 ? 1 : (strstrt(word(names, i + 1), "_defaults") ? 2 : 3)
set style line 101 lw 2.5
if (kind eq "step") {
  set xrange [0.3:*]
  set ylabel "|x - x_d| [m]"
  plot for [i=0:n-1] csv using 1:(column(2 + 5 * i)) with lines lw (style(i) == 1 ? 2.5 : 1.3) dt style(i) lc i + 1 title word(names, i + 1)
  set ylabel "orientation error [deg]"
  plot for [i=0:n-1] csv using 1:(column(3 + 5 * i) * 180 / pi) with lines lw (style(i) == 1 ? 2.5 : 1.3) dt style(i) lc i + 1 title word(names, i + 1)
} else {
  set xrange [0.2:2.5]
  set yrange [0:130]
  set ylabel "normal force [N] (clipped at 130)"
  plot for [i=0:n-1] csv using 1:(column(4 + 5 * i)) with lines lw (style(i) == 1 ? 2.5 : 1.3) dt style(i) lc i + 1 title word(names, i + 1)
}
set autoscale y
set logscale y
set format y "10^{%T}"
set ylabel "max_i |u_i| / T_i (before any clip)"
plot for [i=0:n-1] csv using 1:(column(5 + 5 * i)) with lines lw (style(i) == 1 ? 2.5 : 1.3) dt style(i) lc i + 1 title word(names, i + 1), \
     1 with lines lc rgb "#000000" lw 1 dt 4 title "T_i"
if (kind eq "impact") {
  set ylabel "max_i |du_i| per 1 ms [N m/s]"
  set xlabel "t [s]"
  plot for [i=0:n-1] csv using 1:(column(6 + 5 * i) > 0 ? column(6 + 5 * i) : 1/0) with lines lw (style(i) == 1 ? 2.5 : 1.3) dt style(i) lc i + 1 title word(names, i + 1), \
       1000 with lines lc rgb "#000000" lw 1 dt 4 title "1000 N m/s"
}
unset multiplot
