# Made by heed bench --scale; run: gnuplot docs/scale.svg.gp
set terminal svg size 900,420 dynamic background rgb 'white'
set output 'docs/scale.svg'
set datafile separator ','
set multiplot layout 1,2 title 'heed: generated assemblies, 1.5 advice constraints per part (one core)'
set logscale y
set key top left
set xlabel 'parts'
set grid
set ylabel 'ms to a violation-free greedy plan'
plot 'docs/scale.csv' using 1:(strcol(2) eq 'improved' && $7 > 0 ? $7 : 1/0) with points pt 7 title 'improved', 'docs/scale.csv' using 1:(strcol(2) eq 'irl-pbrs' && $7 > 0 ? $7 : 1/0) with points pt 7 title 'irl-pbrs'
set ylabel 'fitness tables (MiB)'
plot 'docs/scale.csv' using 1:(strcol(2) eq 'improved' && $12 > 0 ? $12 : 1/0) with points pt 7 title 'improved', 'docs/scale.csv' using 1:(strcol(2) eq 'irl-pbrs' && $12 > 0 ? $12 : 1/0) with points pt 7 title 'irl-pbrs'
unset multiplot
