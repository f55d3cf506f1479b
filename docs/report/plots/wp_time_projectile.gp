# Run from the report folder: gnuplot plots/wp_time_projectile.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/wp_time_projectile.png"
set datafile separator ","
set logscale xy
set format x "1e%T"
set format y "1e%T"
set key outside right top
set grid
set title "projectile: work-precision"
set xlabel "wall time of the run (s, minimum of 5 repeats)"
set ylabel "max error (m)"
plot "wp_projectile.csv" every ::1 using (strcol(2) eq "euler" ? $11 : NaN):8 with linespoints title "euler", \
     "wp_projectile.csv" every ::1 using (strcol(2) eq "verlet" ? $11 : NaN):8 with linespoints title "verlet", \
     "wp_projectile.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $11 : NaN):8 with linespoints title "verlet-slides-start", \
     "wp_projectile.csv" every ::1 using (strcol(2) eq "leapfrog" ? $11 : NaN):8 with linespoints title "leapfrog", \
     "wp_projectile.csv" every ::1 using (strcol(2) eq "staggered" ? $11 : NaN):8 with linespoints title "staggered", \
     "wp_projectile.csv" every ::1 using (strcol(2) eq "rk4" ? $11 : NaN):8 with linespoints title "rk4", \
     "wp_projectile.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $11 : NaN):8 with linespoints title "velocity-verlet"

unset output
