# [AI] Fig. 5: Test 2, components of the impedance and tracking errors.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
nargs = ARGC; a4 = ARG4; a5 = ARG5; a6 = ARG6
load dir."/common.gp"
set multiplot layout 2,1 title label.": impedance error and tracking error"
set ylabel "ξ̃ [m]"
plot csv using "t":"xi1" with lines ls 1 title "ξ̃_1", '' using "t":"xi2" with lines ls 2 title "ξ̃_2"
set xlabel "t [s]"
set ylabel "x̃ = x_d - x [m]"
plot csv using "t":(column("xd1")-column("x1")) with lines ls 1 title "x̃_1", \
     '' using "t":(column("xd2")-column("x2")) with lines ls 2 title "x̃_2"
unset multiplot
