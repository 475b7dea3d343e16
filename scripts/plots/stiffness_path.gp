# [SS] Figs. 7, 8: desired path and end-effector trajectory in the task space, on the surface.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
load dir."/common.gp"
set multiplot layout 1,2 title label.": path tracking"
set size ratio -1
set key top left
set xlabel "x [m]"
set ylabel "y [m]"
set title "top view"
plot csv using "xd1":"xd2" with lines ls 4 title "desired x_d", '' using "x1":"x2" with lines ls 1 title "end effector x"
set size noratio
set title "height"
set xlabel "t [s]"
set ylabel "z [m]"
set key bottom left
plot csv using "t":"xd3" with lines ls 4 title "desired z_d", '' using "t":"x3" with lines ls 1 title "end effector z"
unset multiplot
