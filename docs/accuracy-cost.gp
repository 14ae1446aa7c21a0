# Plot of docs/accuracy-cost.dat: gnuplot docs/accuracy-cost.gp (from the repository root)
set terminal pngcairo size 1100,480 font ",10"
set output "docs/accuracy-cost.png"
set multiplot layout 1,2
set logscale xy
set xlabel "wall time per run (s)"
set ylabel "L1(rho)"
set grid
set key bottom left
set title "Sod, t = 0.2 (N = 100 ... 6400)"
plot "docs/accuracy-cost.dat" index 0 using 4:6 with linespoints title "standard", \
     "" index 1 using 4:6 with linespoints title "riemann", \
     "" index 2 using 4:6 with linespoints title "riemann2"
set title "seed tube 0.3 | 0.1 GPa, t = 4 us"
plot "docs/accuracy-cost.dat" index 3 using 4:6 with linespoints title "standard", \
     "" index 4 using 4:6 with linespoints title "riemann", \
     "" index 5 using 4:6 with linespoints title "riemann2"
unset multiplot
