# Run from the report folder: gnuplot plots/wp_h_pendulum_170.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/wp_h_pendulum_170.png"
set datafile separator ","
set logscale xy
set format x "1e%T"
set format y "1e%T"
set key outside right top
set grid
set title "pendulum_170: max error over the run against h"
set xlabel "h (s)"
set ylabel "max error (rad)"
plot "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints title "euler (no fit)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints title "verlet (p = 2.00)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints title "verlet-slides-start (p = 1.00)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints title "leapfrog (p = 2.00)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints title "staggered (p = 2.00)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints title "rk4 (p = 5.17)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints title "velocity-verlet (p = 2.00)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 2 lc rgb 'black' title "unstable (ρ > 1)", \
     "wp_pendulum_170.csv" every ::1 using (strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 2 lc rgb 'red' title "diverged (drawn at 1e3)"

unset output
