# [SS] Figs. 1, 4, 9, 12, 14: position errors x - x_d in the task space.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
load dir."/common.gp"
set multiplot layout 3,1 title label.": position errors in the task space"
set lmargin 12
set ylabel "x - x_d [m]"
plot csv using "t":"xbar1" with lines ls 1 title "x"
set ylabel "y - y_d [m]"
plot csv using "t":"xbar2" with lines ls 2 title "y"
set xlabel "t [s]"
set ylabel "z - z_d [m]"
plot csv using "t":"xbar3" with lines ls 3 title "z"
unset multiplot
