# [SS] Figs. 3, 6, 10, 13, 15: control torques (forces for a prismatic joint) with the limits T_i.
# ARG4 = "N" makes the third joint a force in N (the SCARA's prismatic joint).
dir = system("dirname '".ARG0."'")
csv = ARG1; out = ARG2; label = ARG3
unit3 = (ARGC >= 4 && ARG4 eq "N") ? "N" : "N m"
name3 = (unit3 eq "N") ? "force" : "torque"
load dir."/common.gp"
set multiplot layout 3,1 title label.": control torques applied, with the limits ±T_i"
set lmargin 12
set key outside right
set ylabel "τ_1 [N m]"
plot csv using "t":"tau1" with lines ls 1 title "τ_1", '' using "t":"limit1" with lines ls 4 title "±T_1", '' using "t":(-column("limit1")) with lines ls 4 notitle
set ylabel "τ_2 [N m]"
plot csv using "t":"tau2" with lines ls 2 title "τ_2", '' using "t":"limit2" with lines ls 4 title "±T_2", '' using "t":(-column("limit2")) with lines ls 4 notitle
set xlabel "t [s]"
set ylabel "τ_3 [".unit3."]"
plot csv using "t":"tau3" with lines ls 3 title "τ_3 (".name3.")", '' using "t":"limit3" with lines ls 4 title "±T_3", '' using "t":(-column("limit3")) with lines ls 4 notitle
unset multiplot
