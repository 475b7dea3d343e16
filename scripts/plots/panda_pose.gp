# Panda, [SS] law on the pose, side by side with the position law on the same scene (friction at
# the tool tip): the tool's tilt from perpendicular (from the logged quaternion qw..qz: the angle
# of the tool's z axis from the vertical), the tool point's y against x_d, the contact force
# against (26), the moment |m| of the pose law's rotational part (what holds the tool against the
# friction's moment about the flange; the contact at the tool point itself exerts none, me = 0),
# and the pose law's |u_i| / T_i. ARG4: the position law's CSV.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3; other = ARG4
load dir."/common.gp"
# the tool's z axis, vertical component: 1 - 2 (qx^2 + qy^2)
tilt(w, x, y, z) = acos(abs(1 - 2 * (x**2 + y**2)) < 1 ? abs(1 - 2 * (x**2 + y**2)) : 1) * 180 / pi
set terminal pngcairo size 1000,1200 enhanced font "Sans,12" linewidth 1.5
set output out
set multiplot layout 5,1 title label
set lmargin 12
set ylabel "tilt [deg]"
set key top left
plot csv using "t":(tilt(column("qw"), column("qx"), column("qy"), column("qz"))) with lines ls 1 title "pose law", \
     other using "t":(tilt(column("qw"), column("qx"), column("qy"), column("qz"))) with lines ls 2 title "position law"
set ylabel "y [m]"
plot csv using "t":"x2" with lines ls 1 title "tool point y, pose law", \
     other using "t":"x2" with lines ls 2 title "position law", \
     csv using "t":"xd2" with lines ls 4 title "x_d y"
set ylabel "||f_e|| [N]"
set key top right
plot csv using "t":(sqrt(column("fe1")**2 + column("fe2")**2 + column("fe3")**2)) with lines ls 1 title "contact force, pose law", \
     other using "t":(sqrt(column("fe1")**2 + column("fe2")**2 + column("fe3")**2)) with lines ls 2 title "position law", \
     csv using "t":(sqrt(column("fd1")**2 + column("fd2")**2 + column("fd3")**2)) with lines ls 4 title "(26), pose law"
set ylabel "moment [N m]"
plot csv using "t":(sqrt(column("mR1")**2 + column("mR2")**2 + column("mR3")**2)) with lines ls 1 title "|m|, the pose law's rotational moment", \
     csv using "t":(sqrt(column("me1")**2 + column("me2")**2 + column("me3")**2)) with lines ls 4 title "|m_e|, the contact's about the tool point"
set xlabel "t [s]"
set ylabel "|u_i| / T_i"
set yrange [0:1.05]
set key top right horizontal
plot for [i=1:7] csv using "t":(abs(column("u".i))/column("limit".i)) with lines lw 1.5 title "joint ".i, \
     1 with lines ls 9 title "limit"
unset multiplot
