# The comparison's table as a chart (ictl_arena's arena_chart.csv: one row per controller and
# tuning, the library's plant; columns found by name): six figures of merit, one panel each.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
load dir."/common.gp"
set terminal pngcairo size 1300,1100 enhanced font "Sans,11" linewidth 1.3
set output out
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.8
set xtics rotate by -40 left noenhanced
set key off autotitle columnheader
set grid ytics
set multiplot layout 3, 2 title label
bar(col) = column(col) > 0 ? column(col) : 1/0
set logscale y
set format y "10^{%T}"
set title "step (0.4 m, 90 deg): max_i |u_i| / T_i before any clip"
plot csv using (bar("step_max_u_over_T")):xtic(1) lc rgb "#1f77b4", 1 with lines lc rgb "#000000" dt 4
set title "step: ticks that would stop a Franka"
plot csv using (bar("step_stop_events")):xtic(1) lc rgb "#d62728"
set title "impact at 0.5 m/s: peak contact force [N]"
plot csv using (bar("impact_050_force_peak")):xtic(1) lc rgb "#ff7f0e"
set title "tracking a circle (16 cm/s): rms position error [mm]"
plot csv using (bar("tracking_pose_rms") * 1000):xtic(1) lc rgb "#2ca02c"
set title "unknown 2 kg payload, same circle: rms position error [mm]"
plot csv using (bar("payload_pose_rms") * 1000):xtic(1) lc rgb "#9467bd"
unset logscale y
set format y "%g"
set title "table 2 cm high: final force - designed force [N]"
plot csv using (column("press_high_force_error")):xtic(1) lc rgb "#444444"
unset multiplot
