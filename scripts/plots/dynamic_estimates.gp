# [AI] Figs. 4 and 8: estimates of the inertial parameters theta_d1..3 (N m s^2/rad), true dashed.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
nargs = ARGC; a4 = ARG4; a5 = ARG5; a6 = ARG6
load dir."/common.gp"
set multiplot layout 3,1 title label.": estimates of the dynamic parameters θ̂_{d1}, θ̂_{d2}, θ̂_{d3}"
set lmargin 12
set ylabel "θ̂_{d1} [N m s^2/rad]"
plot csv using "t":"thd1" with lines ls 1 title "θ̂_{d1}", 2.351 with lines ls 4 title "θ_{d1} = 2.351"
set ylabel "θ̂_{d2} [N m s^2/rad]"
plot csv using "t":"thd2" with lines ls 2 title "θ̂_{d2}", 0.084 with lines ls 4 title "θ_{d2} = 0.084"
set xlabel "t [s]"
set ylabel "θ̂_{d3} [N m s^2/rad]"
plot csv using "t":"thd3" with lines ls 3 title "θ̂_{d3}", 0.102 with lines ls 4 title "θ_{d3} = 0.102"
unset multiplot
