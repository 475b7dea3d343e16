# Panda, [SS] law on the table: the tool point against x_d and the table (z, and y when sliding),
# the contact force against the equilibrium (26), and each joint's command as a share of its limit
# T_i (|u_i| / T_i < 1 is the guarantee of (16)). ARG4: the drop from x(0) to the table [m].
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3; drop = ARG4 + 0
load dir."/common.gp"
stats csv using "x3" every ::0::0 nooutput
table = STATS_min - drop  # the table lies `drop` below the tool point at t = 0
set terminal pngcairo size 1000,1000 enhanced font "Sans,12" linewidth 1.5
set output out
set multiplot layout 4,1 title label
set lmargin 12
set ylabel "z [m]"
set key bottom right
set arrow 1 from graph 0, first table to graph 1, first table nohead ls 9 back
plot csv using "t":"x3" with lines ls 1 title "tool point z", \
     '' using "t":"xd3" with lines ls 4 title "x_d z"
unset arrow 1
set ylabel "y [m]"
plot csv using "t":"x2" with lines ls 1 title "tool point y", \
     '' using "t":"xd2" with lines ls 4 title "x_d y"
set ylabel "||f_e|| [N]"
set key top right
plot csv using "t":(sqrt(column("fe1")**2 + column("fe2")**2 + column("fe3")**2)) with lines ls 1 title "contact force", \
     '' using "t":(sqrt(column("fd1")**2 + column("fd2")**2 + column("fd3")**2)) with lines ls 4 title "at the equilibrium (26)"
set xlabel "t [s]"
set ylabel "|u_i| / T_i"
set yrange [0:1.05]
set key top right horizontal
plot for [i=1:7] csv using "t":(abs(column("u".i))/column("limit".i)) with lines lw 1.5 title "joint ".i, \
     1 with lines ls 9 title "limit"
unset multiplot
