# Run from the report folder: gnuplot plots/stability_damped_spring.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/stability_damped_spring.png"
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
set print "plots/stability_damped_spring.area.txt"
set yrange [0.4:1.6]
set xrange [0:4]
set key outside right top
set grid
set title "damped_spring (ζ = 0.2): stable where ρ ≤ 1"
set xlabel "h ω"
set ylabel "spectral radius ρ of one step"
plot "stability_curve.csv" every ::1 using ((strcol(1) eq "damped_spring" && strcol(3) eq "euler") ? $4 : NaN):5 with lines lw 2 title "euler", \
     "stability_curve.csv" every ::1 using ((strcol(1) eq "damped_spring" && strcol(3) eq "verlet-backward") ? $4 : NaN):5 with lines lw 2 title "verlet-backward", \
     "stability_curve.csv" every ::1 using ((strcol(1) eq "damped_spring" && strcol(3) eq "verlet-pc") ? $4 : NaN):5 with lines lw 2 title "verlet-pc", \
     "stability_curve.csv" every ::1 using ((strcol(1) eq "damped_spring" && strcol(3) eq "verlet-viscous") ? $4 : NaN):5 with lines lw 2 title "verlet-viscous", \
     "stability_curve.csv" every ::1 using ((strcol(1) eq "damped_spring" && strcol(3) eq "staggered") ? $4 : NaN):5 with lines lw 2 title "staggered", \
     "stability_curve.csv" every ::1 using ((strcol(1) eq "damped_spring" && strcol(3) eq "rk4") ? $4 : NaN):5 with lines lw 2 title "rk4", \
     "stability_curve.csv" every ::1 using ((strcol(1) eq "damped_spring" && strcol(3) eq "velocity-verlet") ? $4 : NaN):5 with lines lw 2 title "velocity-verlet", \
     1 with lines dt 2 lc rgb 'black' title 'ρ = 1'

print sprintf("%.1f %.1f %.1f %.1f", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)
unset print
unset output
