# [AI] Fig. 9: Test 2, components of the interaction force.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
nargs = ARGC; a4 = ARG4; a5 = ARG5; a6 = ARG6
load dir."/common.gp"
set title label.": components of the interaction force f_e"
set xlabel "t [s]"
set ylabel "f_e [N]"
plot csv using "t":"fe1" with lines ls 1 title "f_{e1}", '' using "t":"fe2" with lines ls 2 title "f_{e2}", \
     '' using "t":(sqrt(column("fe1")**2 + column("fe2")**2)) with lines ls 4 title "||f_e||"
