# Run from the report folder: gnuplot plots/stability_damped_spring.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/stability_damped_spring.png"
set datafile separator ","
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

unset output
