# Written by docs/accuracy-cost-impact.py; from the repository root:
#   gnuplot docs/data/accuracy-cost-impact/plot.gp
set terminal pngcairo size 1400,520 font ",10"
set output "docs/accuracy-cost-impact.png"
set multiplot layout 1,2
set logscale xy
set format y "10^{%L}"
set grid
set key outside right
set xlabel "wall time per run (s, two threads)"
set title "plate 6061-T6 on 6061-T6 at 6.7 km/s, 100 ... 800 particles"
set ylabel "|plateau pressure error|"
plot "docs/data/accuracy-cost-impact/plate.dat" index 0 using 3:4 with linespoints lw 2 pt 7 lc rgb "#1f77b4" title "riemann", \
     "docs/data/accuracy-cost-impact/plate.dat" index 1 using 3:4 with linespoints lw 2 pt 7 lc rgb "#ff7f0e" title "riemann-hybrid-cd", \
     "docs/data/accuracy-cost-impact/plate.dat" index 2 using 3:4 with linespoints lw 2 pt 7 lc rgb "#2ca02c" title "riemann-hybrid-nc", \
     "docs/data/accuracy-cost-impact/plate.dat" index 3 using 3:4 with linespoints lw 2 pt 7 lc rgb "#d62728" title "riemann-kc", \
     "docs/data/accuracy-cost-impact/plate.dat" index 4 using 3:4 with linespoints lw 2 pt 7 lc rgb "#e377c2" title "riemann-sum", \
     "docs/data/accuracy-cost-impact/plate.dat" index 5 using 3:4 with linespoints lw 2 pt 7 lc rgb "#7f7f7f" title "riemann2", \
     "docs/data/accuracy-cost-impact/plate.dat" index 6 using 3:4 with linespoints lw 2 pt 7 lc rgb "#17becf" title "standard"
set title "4-1289 and 4-1291: RZ 0.4 / 0.2 / 0.1 mm (solid), 3D 0.8 / 0.4 mm (dashed)"
set ylabel "largest |error| of the six velocities"
set arrow 1 from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 3
set arrow 2 from graph 0, first 0.02 to graph 1, first 0.02 nohead dt 3
plot "docs/data/accuracy-cost-impact/debris.dat" index 0 using 4:5 with linespoints lw 2 pt 7 lc rgb "#1f77b4" dt 2 title "riemann 3d", \
     "docs/data/accuracy-cost-impact/debris.dat" index 1 using 4:5 with linespoints lw 2 pt 7 lc rgb "#1f77b4" dt 1 title "riemann rz", \
     "docs/data/accuracy-cost-impact/debris.dat" index 2 using 4:5 with linespoints lw 2 pt 7 lc rgb "#2ca02c" dt 2 title "riemann-hybrid-nc 3d", \
     "docs/data/accuracy-cost-impact/debris.dat" index 3 using 4:5 with linespoints lw 2 pt 7 lc rgb "#2ca02c" dt 1 title "riemann-hybrid-nc rz", \
     "docs/data/accuracy-cost-impact/debris.dat" index 4 using 4:5 with linespoints lw 2 pt 7 lc rgb "#9467bd" dt 2 title "riemann-kc-nc 3d", \
     "docs/data/accuracy-cost-impact/debris.dat" index 5 using 4:5 with linespoints lw 2 pt 7 lc rgb "#9467bd" dt 1 title "riemann-kc-nc rz", \
     "docs/data/accuracy-cost-impact/debris.dat" index 6 using 4:5 with linespoints lw 2 pt 7 lc rgb "#8c564b" dt 2 title "riemann-nc 3d", \
     "docs/data/accuracy-cost-impact/debris.dat" index 7 using 4:5 with linespoints lw 2 pt 7 lc rgb "#8c564b" dt 1 title "riemann-nc rz", \
     "docs/data/accuracy-cost-impact/debris.dat" index 8 using 4:5 with linespoints lw 2 pt 7 lc rgb "#bcbd22" dt 2 title "riemann2-nc 3d", \
     "docs/data/accuracy-cost-impact/debris.dat" index 9 using 4:5 with linespoints lw 2 pt 7 lc rgb "#bcbd22" dt 1 title "riemann2-nc rz", \
     "docs/data/accuracy-cost-impact/debris.dat" index 10 using 4:5 with linespoints lw 2 pt 7 lc rgb "#17becf" dt 2 title "standard 3d", \
     "docs/data/accuracy-cost-impact/debris.dat" index 11 using 4:5 with linespoints lw 2 pt 7 lc rgb "#17becf" dt 1 title "standard rz"
unset multiplot
