# End-effector path on the x-y plane, desired and actual ([AI] Figs. 2 and 6). With ARG4 = radius
# and ARG5, ARG6 = centre, the ring surface is drawn too.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
nargs = ARGC; a4 = ARG4; a5 = ARG5; a6 = ARG6
load dir."/common.gp"
set title label.": trajectory of the end effector on the x-y plane"
set xlabel "x_1 [m]"
set ylabel "x_2 [m]"
set size ratio -1
set key outside right
if (nargs >= 6) {
  set parametric
  set trange [0:2*pi]
  plot real(a5) + real(a4)*cos(t), real(a6) + real(a4)*sin(t) ls 9 title "ring surface, ρ_e = ".a4." m", \
       csv using "xd1":"xd2" with lines ls 4 title "desired x_d", \
       '' using "x1":"x2" with lines ls 1 title "actual x", \
       '' every ::0::0 using "x1":"x2" with points pt 7 ps 1.5 lc rgb "#1f77b4" title "x(0)", \
       '' every ::0::0 using "xd1":"xd2" with points pt 6 ps 1.5 lc rgb "#444444" title "x_d(0)"
} else {
  plot csv using "xd1":"xd2" with lines ls 4 title "desired x_d", \
       '' using "x1":"x2" with lines ls 1 title "actual x", \
       '' every ::0::0 using "x1":"x2" with points pt 7 ps 1.5 lc rgb "#1f77b4" title "x(0)", \
       '' every ::0::0 using "xd1":"xd2" with points pt 6 ps 1.5 lc rgb "#444444" title "x_d(0)"
}
