# SPDX-License-Identifier: MIT
# The plots of bench/results/, drawn from the data files sweepcircle_paper writes.
# Usage: gnuplot -e "dir='bench/results'" bench/paper/plots.gp
# Each plot is skipped when its data file is absent (a run of only some sections). Also draws
# outlines.dat (sweepcircle_bench_outlines --out DIR/outlines) when it is there. Legends sit
# outside the plot area, so they never cover data.
if (!exists("dir")) dir = "bench/results"
has(f) = system("test -s '".dir."/".f."' && echo 1 || echo 0") eq "1"
set terminal svg size 1000,520 dynamic enhanced font "sans,12" background "white"
set grid
set key outside right top

if (has("growth.dat")) {
  set output dir."/growth.svg"
  set title "Time per point, uniform points (wall: cold = fresh process, warm = second run; and CPU)"
  set logscale xy
  set xlabel "n"
  set ylabel "ns per point"
  plot dir."/growth.dat" using 1:2:3:4 with yerrorlines lw 2 title "sweepcircle (AdaptiveKernel)", \
       ""                using 1:5:6:7 with yerrorlines lw 2 title "CGAL Delaunay\\_triangulation\\_2<Epick>", \
       ""                using 1:8 with linespoints dt 2 title "sweepcircle, warm", \
       ""                using 1:9 with linespoints dt 2 title "CGAL, warm", \
       ""                using 1:12 with linespoints lw 2 dt 4 title "sweepcircle, CPU time", \
       ""                using 1:13 with linespoints lw 2 dt 4 title "CGAL, CPU time"
  set output dir."/memory.svg"
  set title "Whole-process peak resident memory per point (input points included)"
  set ylabel "bytes per point"
  plot dir."/growth.dat" using 1:10 with linespoints lw 2 title "sweepcircle", \
       ""                using 1:11 with linespoints lw 2 title "CGAL"
  unset logscale xy
}

if (has("table4.dat")) {
  set output dir."/table4.svg"
  set title "Table 4: boundary point sets, CPU time per point (median)"
  set logscale xy
  set xlabel "n"
  set ylabel "CPU ns per point"
  plot dir."/table4.dat" using 1:2 with linespoints lw 2 title "sweepcircle (AdaptiveKernel)", \
       ""                using 1:3 with linespoints dt 2 title "sweepcircle (FloatKernel)", \
       ""                using 1:4 with linespoints lw 2 title "CGAL Delaunay\\_triangulation\\_2<Epick>"
  unset logscale xy
}

if (has("outlines.dat")) {
  # One block per family (index i - 1); its name is column 1.
  families = system("awk '!/^#/ && NF {print $1}' '".dir."/outlines.dat' | uniq | tr '\\n' ' '")
  set logscale xy
  set xlabel "n"
  set output dir."/outlines_time.svg"
  set title "Outline and pole-less families: CPU time per point (solid: sweepcircle, dashed: CGAL)"
  set ylabel "CPU ns per point"
  plot for [i=1:words(families)] dir."/outlines.dat" index (i - 1) using 2:3 with linespoints lw 2 lc i title word(families, i) noenhanced, \
       for [i=1:words(families)] dir."/outlines.dat" index (i - 1) using 2:4 with linespoints dt 2 lc i notitle
  set output dir."/outlines_ratio.svg"
  set title "Speed against CGAL per family (CGAL time / sweepcircle time; above 1: sweepcircle faster)"
  set ylabel "CGAL / sweepcircle"
  set yrange [0.25:8]
  plot for [i=1:words(families)] dir."/outlines.dat" index (i - 1) using 2:($4 / $3) with linespoints lw 2 lc i title word(families, i) noenhanced, \
       1 with lines lc rgb "black" dt 3 notitle
  set yrange [*:*]
  unset logscale xy
}

ksweep = system("cd '".dir."' && ls ksweep_*.dat 2>/dev/null | sort -t_ -k2 -n")
ktitle(f) = "n = ".f[8:strlen(f)-4]
if (strlen(ksweep) > 0) {
  set logscale x 2
  set xlabel "k  (hash table size h = 1 + n / k)"
  set output dir."/ksweep_time.svg"
  set title "Figure 11: time of the triangulation phase against k (uniform)"
  set ylabel "seconds"
  set logscale y
  plot for [f in ksweep] dir."/".f using 1:3 with linespoints lw 2 title ktitle(f)
  unset logscale y
  set output dir."/ksweep_searches.svg"
  set title "Figure 12: frontier searches per site against k (uniform)"
  set ylabel "searches per site"
  set logscale y
  set key top center
  plot for [f in ksweep] dir."/".f using 1:5 with linespoints dt 2 title "table-search, ".ktitle(f), \
       for [f in ksweep] dir."/".f using 1:6 with linespoints dt 3 title "list-search, ".ktitle(f), \
       for [f in ksweep] dir."/".f using 1:7 with linespoints lw 2 title "total, ".ktitle(f)
  unset logscale y
  unset logscale x
  set key outside right top
}

frontier = system("cd '".dir."' && ls frontier_*.dat 2>/dev/null | grep -v frontier_fit")
flabel(f) = f[10:strlen(f)-4]
fa(f) = real(system("awk '$1==\"".flabel(f)."\"{print $2}' '".dir."/frontier_fit.dat'"))
if (strlen(frontier) > 0) {
  set output dir."/frontier.svg"
  set title "Figure 13: frontier size against swept points, with the fit a·i^{2/3}"
  set xlabel "swept points i"
  set ylabel "frontier size f_i"
  set logscale xy
  plot for [f in frontier] dir."/".f using 1:2 with lines lw 2 title flabel(f), \
       for [f in frontier] fa(f) * x**(2.0/3) with lines dt 2 lc rgb "black" \
           title sprintf("%.3f·i^{2/3}", fa(f))
  unset logscale xy
}

if (has("phases.dat")) {
  set output dir."/phases.svg"
  set title "Figure 15: time per phase (sweepcircle, AdaptiveKernel)"
  set style data histograms
  set style histogram rowstacked
  set style fill solid 0.8 border -1
  set boxwidth 0.6
  set xlabel ""
  set ylabel "seconds"
  set xtics rotate by -30
  plot dir."/phases.dat" using 2:xtic(1) title "initialization (pole, keys, sort)", \
       "" using 3 title "triangulation (sweep)", \
       "" using 4 title "finalization", \
       "" using 5 title "rest of the call"
}
