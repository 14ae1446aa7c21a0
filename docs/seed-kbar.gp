# Pressure and density of the seed tube (0.3 | 0.1 GPa, 1600 particles, t = 4 us) for the three
# interactions against the exact solution. Regenerate from the repository root with:
#   for i in standard riemann riemann2; do build/release/examples/shock_tube --case seed-kbar \
#     --interaction $i --output docs/data/seed-kbar-$i.csv --overwrite; done
#   gnuplot docs/seed-kbar.gp
set terminal pngcairo size 1200,800 font ",10"
set output "docs/seed-kbar.png"
set datafile separator ","
set multiplot layout 2,2
set grid
set key top right
set xlabel "x (mm)"
set ylabel "p (GPa)"
set title "pressure"
plot "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:8 with lines lw 2 lc "black" title "exact", \
     "docs/data/seed-kbar-standard.csv" every ::1 using 1:4 with lines lw 1.5 title "standard", \
     "docs/data/seed-kbar-riemann.csv" every ::1 using 1:4 with lines lw 1.5 title "riemann", \
     "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:4 with lines lw 1.5 title "riemann2"
set ylabel "rho (g/cm^3)"
set title "density"
plot "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:6 with lines lw 2 lc "black" title "exact", \
     "docs/data/seed-kbar-standard.csv" every ::1 using 1:2 with lines lw 1.5 title "standard", \
     "docs/data/seed-kbar-riemann.csv" every ::1 using 1:2 with lines lw 1.5 title "riemann", \
     "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:2 with lines lw 1.5 title "riemann2"
set xrange [-0.6:1.4]
set ylabel "p (GPa)"
set title "pressure at the contact (x* = 0.457 mm)"
plot "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:8 with lines lw 2 lc "black" title "exact", \
     "docs/data/seed-kbar-standard.csv" every ::1 using 1:4 with linespoints pt 7 ps 0.4 title "standard", \
     "docs/data/seed-kbar-riemann.csv" every ::1 using 1:4 with linespoints pt 7 ps 0.4 title "riemann", \
     "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:4 with linespoints pt 7 ps 0.4 title "riemann2"
set ylabel "u (km/s)"
set title "velocity at the contact"
plot "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:7 with lines lw 2 lc "black" title "exact", \
     "docs/data/seed-kbar-standard.csv" every ::1 using 1:3 with linespoints pt 7 ps 0.4 title "standard", \
     "docs/data/seed-kbar-riemann.csv" every ::1 using 1:3 with linespoints pt 7 ps 0.4 title "riemann", \
     "docs/data/seed-kbar-riemann2.csv" every ::1 using 1:3 with linespoints pt 7 ps 0.4 title "riemann2"
unset multiplot
