# Panda, [AI] law with an unknown tool and payload: the tracking error |x_d - x| and the impedance
# error |xi~|, the tool length estimate against the true length, link 7's mass estimate against the
# true mass, and the contact force on the wall. ARG4-6: link 7 to flange [m], the true tool length
# [m] and link 7's true mass with tool and payload [kg] (the run's summary prints them).
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3; flange = ARG4 + 0; tool = ARG5 + 0; mass = ARG6 + 0
load dir."/common.gp"
set terminal pngcairo size 1000,1000 enhanced font "Sans,12" linewidth 1.5
set output out
set multiplot layout 4,1 title label
set lmargin 12
set ylabel "error [mm]"
set logscale y
set format y "10^{%T}"
plot csv using "t":(1e3*sqrt((column("xd1")-column("x1"))**2 + (column("xd2")-column("x2"))**2 + (column("xd3")-column("x3"))**2)) with lines ls 1 title "|x_d - x|", \
     '' using "t":(1e3*sqrt(column("xi1")**2 + column("xi2")**2 + column("xi3")**2)) with lines ls 2 title "|{/Symbol x}| of (10)"
unset logscale y
set format y "%g"
set ylabel "tool length [m]"
set key bottom right
plot csv using "t":(column("thk1") - flange) with lines ls 1 title "estimate", \
     tool with lines ls 4 title "true"
set ylabel "link 7 mass [kg]"
plot csv using "t":"thd61" with lines ls 1 title "estimate (link, tool, payload)", \
     mass with lines ls 4 title "true"
set xlabel "t [s]"
set ylabel "||f_e|| [N]"
set key top left
plot csv using "t":(sqrt(column("fe1")**2 + column("fe2")**2 + column("fe3")**2)) with lines ls 1 title "force on the wall"
unset multiplot
