# Panda: the tool's tilt from its start orientation (from the logged quaternion qw..qz: the angle
# of the tool's z axis from the vertical, where it starts), the pose law's run against the position
# law's on the same scene. ARG4: the position law's CSV.
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3; other = ARG4
load dir."/common.gp"
c(x, y) = abs(1 - 2 * (x**2 + y**2))
tilt(x, y) = acos(c(x, y) < 1 ? c(x, y) : 1) * 180 / pi
set title label
set xlabel "t [s]"
set ylabel "tilt [deg]"
set key top left
plot csv using "t":(tilt(column("qx"), column("qy"))) with lines ls 1 title "pose law", \
     other using "t":(tilt(column("qx"), column("qy"))) with lines ls 2 title "position law"
