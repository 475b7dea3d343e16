# [SS] Figs. 2, 5: force error components f_e - f_d (f_d: the contact force at the equilibrium
# (26)) and the normal interaction force ||f_e||.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
load dir."/common.gp"
set multiplot layout 2,1 title label.": force error and normal interaction force"
set lmargin 12
set ylabel "f_e - f_d [N]"
plot csv using "t":(column("fe1")-column("fd1")) with lines ls 1 title "x", \
     '' using "t":(column("fe2")-column("fd2")) with lines ls 2 title "y", \
     '' using "t":(column("fe3")-column("fd3")) with lines ls 3 title "z"
set xlabel "t [s]"
set ylabel "||f_e|| [N]"
plot csv using "t":(sqrt(column("fe1")**2 + column("fe2")**2 + column("fe3")**2)) with lines ls 1 title "normal force ||f_e||", \
     '' using "t":(sqrt(column("fd1")**2 + column("fd2")**2 + column("fd3")**2)) with lines ls 4 title "at the equilibrium (26)"
unset multiplot
