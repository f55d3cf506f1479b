# Run from the report folder: gnuplot plots/collisions_overlap.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/collisions_overlap.png"
set datafile separator ","
set linetype 1 lc rgb '#1f77b4' dt 1 lw 2
set linetype 2 lc rgb '#ff7f0e' dt 2 lw 2
set linetype 3 lc rgb '#2ca02c' dt 3 lw 2
set linetype 4 lc rgb '#d62728' dt 4 lw 2
set linetype 5 lc rgb '#9467bd' dt 5 lw 2
set linetype 6 lc rgb '#8c564b' dt 1 lw 2
set linetype 7 lc rgb '#e377c2' dt 2 lw 2
set linetype 8 lc rgb '#bcbd22' dt 3 lw 2
set linetype 9 lc rgb '#17becf' dt 4 lw 2
set linetype 10 lc rgb '#000080' dt 5 lw 2
set linetype cycle 10
set print "plots/collisions_overlap.area.txt"
set logscale xy
set format y "1e%T"
set key outside right top
set grid
set title "scenes/pile_5k.toml, 1800 frames: mean overlap (m) against time"
set xlabel "ms per frame (1 thread for verletbox; Box2D runs on one)"
set ylabel "mean overlap (m)"
plot "collisions.csv" every ::1 using (strcol(1) eq "verletbox" ? $6 : NaN):7 with points pt 7 ps 1.5 title "verletbox (substeps x passes)", \
     "collisions.csv" every ::1 using (strcol(1) eq "verletbox" ? $6 : NaN):7:(strcol(13)) with labels offset 0,1 font ',8' notitle, \
     "collisions.csv" every ::1 using (strcol(1) eq "box2d" ? $6 : NaN):7 with points pt 5 ps 1.5 title "Box2D 2.4.1 (velocity iterations)", \
     "collisions.csv" every ::1 using (strcol(1) eq "box2d" ? $6 : NaN):7:(strcol(13)) with labels left rotate by 30 offset 0.8,0.4 font ',8' notitle, \
     "collisions_front_overlap.csv" every ::1 using 1:2 with steps lw 2 lc rgb 'black' title 'Pareto front'

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
unset print
unset output
