# Run from the report folder: gnuplot plots/energy_spring.gp
set terminal pngcairo noenhanced size 1000,600 font ",11"
set output "plots/energy_spring.png"
set datafile separator ","
set logscale xy
set format x "1e%T"
set format y "1e%T"
set key outside right top
set grid
set title "spring: energy error over 1000000 steps of h = 0.01 s"
set xlabel "t (s)"
set ylabel "|E - E_exact| / E_0 (max since the previous sample)"
plot "energy_spring.csv" every ::1 using (strcol(2) eq "euler" ? $5 : NaN):6 with lines title "euler", \
     "energy_spring.csv" every ::1 using (strcol(2) eq "verlet" ? $5 : NaN):6 with lines title "verlet", \
     "energy_spring.csv" every ::1 using (strcol(2) eq "verlet-slides-start" ? $5 : NaN):6 with lines title "verlet-slides-start", \
     "energy_spring.csv" every ::1 using (strcol(2) eq "leapfrog" ? $5 : NaN):6 with lines title "leapfrog", \
     "energy_spring.csv" every ::1 using (strcol(2) eq "staggered" ? $5 : NaN):6 with lines title "staggered", \
     "energy_spring.csv" every ::1 using (strcol(2) eq "rk4" ? $5 : NaN):6 with lines title "rk4", \
     "energy_spring.csv" every ::1 using (strcol(2) eq "velocity-verlet" ? $5 : NaN):6 with lines title "velocity-verlet"

unset output
