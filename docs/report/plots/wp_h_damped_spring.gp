# Run from the report folder: gnuplot plots/wp_h_damped_spring.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/wp_h_damped_spring.png"
set datafile separator ","
set logscale xy
set format x "1e%T"
set format y "1e%T"
set key outside right top
set grid
set title "damped_spring: max error over the run against h"
set xlabel "h (s)"
set ylabel "max error (m)"
plot "wp_damped_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints title "euler (p = 1.00)", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "verlet-backward" ? $3 : NaN):8 with linespoints title "verlet-backward (p = 1.00)", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "verlet-pc" ? $3 : NaN):8 with linespoints title "verlet-pc (p = 2.00)", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "verlet-pc-slides-start" ? $3 : NaN):8 with linespoints title "verlet-pc-slides-start (p = 1.00)", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "verlet-viscous" ? $3 : NaN):8 with linespoints title "verlet-viscous (p = 1.00)", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints title "staggered (p = 2.00)", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints title "rk4 (p = 4.02)", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints title "velocity-verlet (p = 2.00)", \
     "wp_damped_spring.csv" every ::1 using (strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 2 lc rgb 'black' title "unstable (ρ > 1)", \
     "wp_damped_spring.csv" every ::1 using (strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 2 lc rgb 'red' title "diverged (drawn at 1e3)"

unset output
