# [AI] Figs. 3 and 7: estimates of the kinematic parameters (link lengths) and of the gravity
# parameters theta_d4, theta_d5 (the dynamic parameters in N m), true values dashed.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
nargs = ARGC; a4 = ARG4; a5 = ARG5; a6 = ARG6
load dir."/common.gp"
set multiplot layout 2,1 title label.": estimates of kinematic and dynamic parameters"
set ylabel "θ̂_k [m]"
plot csv using "t":"thk1" with lines ls 1 title "θ̂_{k1}", '' using "t":"thk2" with lines ls 2 title "θ̂_{k2}", \
     0.45 with lines ls 4 title "θ_{k1} = θ_{k2} = 0.45 m"
set xlabel "t [s]"
set ylabel "θ̂_{d4}, θ̂_{d5} [N m]"
plot csv using "t":"thd4" with lines ls 1 title "θ̂_{d4}", '' using "t":"thd5" with lines ls 2 title "θ̂_{d5}", \
     38.465 with lines ls 4 title "θ_{d4} = 38.465", 1.825 with lines lc rgb "#d62728" lw 1.5 dt 2 title "θ_{d5} = 1.825"
unset multiplot
