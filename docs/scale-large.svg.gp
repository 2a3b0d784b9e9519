# Made by heed bench --scale; run: gnuplot docs/scale-large.svg.gp
set terminal svg size 1200,420 dynamic background rgb 'white'
set output "docs/scale-large.svg"
set datafile separator ','
set multiplot layout 1,3 title 'heed: generated assemblies, 1.5 advice constraints per part (one core)'
set logscale xy
set key bottom right font ',9'
set offsets graph 0.1, graph 0.1, graph 0.3, graph 0.1
set xlabel 'parts'
set grid
set ylabel 'milliseconds'
plot "docs/scale-large.csv" using 1:(strcol(2) eq 'improved' && $7 > 0 ? $7 : 1/0) with points pt 7 title 'advice to a valid plan, improved', "docs/scale-large.csv" using 1:(strcol(2) eq 'improved' && $17 > 0 ? $17 : 1/0) with points pt 7 title 'slowest REPL answer, improved', 50 with lines dt 2 lc 'grey' title '50 ms'
set ylabel 'MiB'
plot "docs/scale-large.csv" using 1:(strcol(2) eq 'improved' && $12 > 0 ? $12 : 1/0) with points pt 7 title 'fitness tables, improved', "docs/scale-large.csv" using 1:(strcol(2) eq 'improved' && $18 > 0 ? $18 : 1/0) with points pt 7 title 'peak RSS, improved', 1024 with lines dt 2 lc 'grey' title '1 GiB'
set ylabel 'milliseconds to count the sequences'
plot "docs/scale-large.csv" using 1:(strcol(2) eq 'improved' && $15 > 0 ? $15 : 1/0) with points pt 7 title 'count (ms), improved'
unset multiplot
