# [AI] Fig. 1: Test 1, components of the impedance error.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
nargs = ARGC; a4 = ARG4; a5 = ARG5; a6 = ARG6
load dir."/common.gp"
set multiplot layout 2,1 title label.": components of the impedance error ξ̃ = x_d - x - x_{fe}"
set ylabel "ξ̃ [m]"
set xrange [0:*]
plot csv using "t":"xi1" with lines ls 1 title "ξ̃_1", '' using "t":"xi2" with lines ls 2 title "ξ̃_2"
set xrange [1:*]
set xlabel "t [s]"
set ylabel "ξ̃ [m], from t = 1 s"
plot csv using "t":"xi1" with lines ls 1 title "ξ̃_1", '' using "t":"xi2" with lines ls 2 title "ξ̃_2"
unset multiplot
