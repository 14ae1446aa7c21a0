# Written by examples/accuracy_cost with accuracy-cost.dat; from the repository root:
#   gnuplot docs/accuracy-cost.gp
set terminal pngcairo size 1400,920 font ",10"
set output "docs/accuracy-cost.png"
set multiplot layout 2,2
set logscale xy
set format y "10^{%L}"
set grid
set key outside right
set xlabel "wall time per run (s, one thread)"
set ylabel "L1(rho)"
names = "standard riemann riemann-kc riemann2 riemann2-kc riemann-sum riemann2-sum riemann2s-sum riemann-hf-sum riemann2-hf-sum riemann-hllc-sum riemann-exact-sum"
set title "sod, SSP-RK2, N = 100 ... (doubling)"
plot for [k=0:11] "docs/accuracy-cost.dat" index 0+k using 4:6 with linespoints lw 2 pt 7 lc k+1 dt 1+k/8 title word(names, k+1)
set title "seed-kbar, SSP-RK2, N = 100 ... (doubling)"
plot for [k=0:11] "docs/accuracy-cost.dat" index 24+k using 4:6 with linespoints lw 2 pt 7 lc k+1 dt 1+k/8 title word(names, k+1)
set title "sod, leapfrog, N = 100 ... (doubling)"
plot for [k=0:11] "docs/accuracy-cost.dat" index 12+k using 4:6 with linespoints lw 2 pt 7 lc k+1 dt 1+k/8 title word(names, k+1)
set title "seed-kbar, leapfrog, N = 100 ... (doubling)"
plot for [k=0:11] "docs/accuracy-cost.dat" index 36+k using 4:6 with linespoints lw 2 pt 7 lc k+1 dt 1+k/8 title word(names, k+1)
unset multiplot
