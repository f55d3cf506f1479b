# Run from the report folder: gnuplot plots/verlet_start.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/verlet_start.png"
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
set print "plots/verlet_start.area.txt"
set logscale xy
set format x "1e%T"
set format y "1e%T"
set key outside right top
set grid
set title "Verlet start: slides' x1 = x0 + h v0 (dashed) against x1 = x0 + h v0 + h²/2 a0"
set xlabel "h (s)"
set ylabel "max error / size of the motion"
plot "wp_projectile.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):($8/20.003609674256293) with linespoints title "projectile: verlet", \
     "wp_projectile.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):($8/20.003609674256293) with linespoints dt 2 title "projectile: verlet-slides-start", \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):($8/1) with linespoints title "spring: verlet", \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):($8/1) with linespoints dt 2 title "spring: verlet-slides-start", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "verlet-pc" ? $3 : NaN):($8/1) with linespoints title "damped_spring: verlet-pc", \
     "wp_damped_spring.csv" every ::1 using (strcol(2) eq "verlet-pc-slides-start" ? $3 : NaN):($8/1) with linespoints dt 2 title "damped_spring: verlet-pc-slides-start", \
     "wp_pendulum_10.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):($8/0.17453292519943295) with linespoints title "pendulum_10: verlet", \
     "wp_pendulum_10.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):($8/0.17453292519943295) with linespoints dt 2 title "pendulum_10: verlet-slides-start", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):($8/2.9670597283903604) with linespoints title "pendulum_170: verlet", \
     "wp_pendulum_170.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):($8/2.9670597283903604) with linespoints dt 2 title "pendulum_170: verlet-slides-start"

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
unset print
unset output
