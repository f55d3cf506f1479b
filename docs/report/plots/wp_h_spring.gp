# Run from the report folder: gnuplot plots/wp_h_spring.gp
set terminal pngcairo noenhanced size 1260,1000 font ",10"
set output "plots/wp_h_spring.png"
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
set print "plots/wp_h_spring.area.txt"
set logscale xy
set format x "1e%T"
set format y "1e%T"
unset key
set grid
set xlabel "h (s)"
set ylabel "max error (m)"
set multiplot layout 3,3 rowsfirst title "spring: max error over the run against h, one panel per integrator (the others in grey); black circles: unstable (ρ > 1), red crosses: diverged (drawn at 1e3)"
set title "euler (p = 1.00)"
plot "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints lt 1 dt 1 lw 2 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "euler" && strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 1.5 lc rgb 'black' notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "euler" && strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 1.5 lc rgb 'red' notitle

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
set title "verlet (p = 2.00)"
plot "wp_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints lt 2 dt 1 lw 2 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" && strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 1.5 lc rgb 'black' notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" && strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 1.5 lc rgb 'red' notitle

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
set title "verlet-slides-start (p = 1.00)"
plot "wp_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints lt 3 dt 1 lw 2 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" && strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 1.5 lc rgb 'black' notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" && strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 1.5 lc rgb 'red' notitle

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
set title "leapfrog (p = 2.00)"
plot "wp_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints lt 4 dt 1 lw 2 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" && strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 1.5 lc rgb 'black' notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" && strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 1.5 lc rgb 'red' notitle

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
set title "staggered (p = 2.00)"
plot "wp_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints lt 5 dt 1 lw 2 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" && strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 1.5 lc rgb 'black' notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" && strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 1.5 lc rgb 'red' notitle

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
set title "rk4 (p = 3.98)"
plot "wp_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints lt 6 dt 1 lw 2 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" && strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 1.5 lc rgb 'black' notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" && strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 1.5 lc rgb 'red' notitle

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
set title "velocity-verlet (p = 2.00)"
plot "wp_spring.csv" every ::1 using (strcol(2) eq "euler" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $3 : NaN):8 with linespoints lc rgb '#c8c8c8' dt 1 lw 1 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $3 : NaN):8 with linespoints lt 7 dt 1 lw 2 notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" && strcol(6) eq "unstable" ? $3 : NaN):8 with points pt 6 ps 1.5 lc rgb 'black' notitle, \
     "wp_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" && strcol(6) eq "diverged" ? $3 : NaN):(1e3) with points pt 2 ps 1.5 lc rgb 'red' notitle

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
unset multiplot
unset print
unset output
