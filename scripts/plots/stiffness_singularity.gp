# [SS] Fig. 11: |det J| of ROTRADI over the q2-q3 plane (q1 = -5 deg), with the joint path of Test 3a.
# ARG4 = the grid CSV (columns q2, q3, detJ).
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3; grid = ARG4
load dir."/common.gp"
set title label.": singularity of the anthropomorphic robot (|det J| on the q_2-q_3 plane, q_1 = -5 deg)"
set xlabel "q_2 [deg]"
set ylabel "q_3 [deg]"
set cblabel "|det J| [m^3]"
set size ratio -1
set xrange [-180:180]
set yrange [-180:180]
set xtics 45
set ytics 45
set key outside bottom center vertical
set palette defined (0 "#2b0052", 0.03 "#5c3a9e", 0.1 "#3e8fc2", 0.3 "#8fd3a0", 1 "#fdf5b0")
r2d = 180/pi
plot grid using (column("q2")*r2d):(column("q3")*r2d):(abs(column("detJ"))) with image notitle, \
     csv using (column("q2")*r2d):(column("q3")*r2d) with lines lw 3 lc rgb "#ff2020" title "Test 3a joint path", \
     csv every ::0::0 using (column("q2")*r2d):(column("q3")*r2d) with points pt 7 ps 1.5 lc rgb "#ff2020" title "q(0) = [-5, 55, -85] deg", \
     "+" using (45):(-90) every ::0::0 with points pt 2 ps 2.5 lw 3 lc rgb "#ff9900" title "singular q = [-5, 45, -90] deg"
