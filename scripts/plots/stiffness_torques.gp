# [SS] Figs. 3, 6, 10, 13, 15: control torques (forces for a prismatic joint) with the limits T_i.
# ARG4 = "N" makes the third joint a force in N (the SCARA's prismatic joint).
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
unit3 = (ARGC >= 4 && ARG4 eq "N") ? "N" : "N m"
name3 = (unit3 eq "N") ? "force" : "torque"
load dir."/common.gp"
stats csv using "limit1" nooutput
T1 = STATS_max
stats csv using "limit2" nooutput
T2 = STATS_max
stats csv using "limit3" nooutput
T3 = STATS_max
set multiplot layout 3,1 title label.": control torques applied, with the limits ±T_i"
set lmargin 12
set ylabel "τ_1 [N m]"
set yrange [-1.2*T1:1.2*T1]
plot csv using "t":"tau1" with lines ls 1 title "τ_1", T1 with lines ls 4 title "±T_1", -T1 with lines ls 4 notitle
set ylabel "τ_2 [N m]"
set yrange [-1.2*T2:1.2*T2]
plot csv using "t":"tau2" with lines ls 2 title "τ_2", T2 with lines ls 4 title "±T_2", -T2 with lines ls 4 notitle
set xlabel "t [s]"
set ylabel "τ_3 [".unit3."]"
set yrange [-1.2*T3:1.2*T3]
plot csv using "t":"tau3" with lines ls 3 title "τ_3 (".name3.")", T3 with lines ls 4 title "±T_3", -T3 with lines ls 4 notitle
unset multiplot
