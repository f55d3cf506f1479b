# Run from the report folder: gnuplot plots/collisions_energy.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/collisions_energy.png"
set datafile separator ","
set logscale xy
set format y "1e%T"
set key outside right top
set grid
set title "scenes/pile_5k.toml, 600 frames: kinetic energy left (J) against time"
set xlabel "ms per frame (1 thread for verletbox; Box2D runs on one)"
set ylabel "kinetic energy left (J)"
plot "collisions.csv" every ::1 using (strcol(1) eq "verletbox" ? $6 : NaN):9 with points pt 7 ps 1.5 title "verletbox (substeps x passes)", \
     "collisions.csv" every ::1 using (strcol(1) eq "verletbox" ? $6 : NaN):9:(strcol(13)) with labels offset 0,1 font ',8' notitle, \
     "collisions.csv" every ::1 using (strcol(1) eq "box2d" ? $6 : NaN):9 with points pt 5 ps 1.5 title "Box2D 2.4.1 (velocity iterations)", \
     "collisions.csv" every ::1 using (strcol(1) eq "box2d" ? $6 : NaN):9:(strcol(13)) with labels left rotate by 30 offset 0.8,0.4 font ',8' notitle, \
     "collisions_front_energy.csv" every ::1 using 1:3 with steps lw 2 lc rgb 'black' title 'Pareto front'

unset output
