# Made from heed bench --ask --csv docs/ask.csv (docs/performance.md, "Asking"); run: gnuplot docs/ask.svg.gp
set terminal svg size 900,480 dynamic background rgb 'white'
set output 'docs/ask.svg'
set datafile separator ','
set title 'heed :ask: questions until the advice is the target'
set key inside left top Left reverse font ',9' spacing 1.0 samplen 2
set xrange [1:200]
set yrange [3:1000]
set xlabel 'log2 of the physically valid sequences (bits)'
set ylabel 'questions (mean over the targets)'
set grid
set logscale xy
plot x with lines lt 0 title 'the bound', 1.05*x with lines dt 2 title '1.05 x the bound', \
     'docs/ask.csv' using 8:(strcol(3) eq 'total' ? $6 : 1/0) with points pt 7 ps 1.2 title 'total orders', \
     'docs/ask.csv' using 8:(strcol(3) eq 'partial' ? $6 : 1/0) with points pt 5 ps 1.2 title 'partial orders', \
     'docs/ask.csv' using 8:(strcol(3) eq 'partial' ? $9 : 1/0) with points pt 4 ps 1.2 title 'partial orders, naive questioner', \
     'docs/ask.csv' using 8:(strcol(3) eq 'partial' ? $9 / 2 : 1/0) with points pt 1 ps 1.5 title 'partial orders, the goal (half the naive)', \
     'docs/ask.csv' using 8:(strcol(3) eq 'partial' ? $12 : 1/0) with points pt 6 ps 1.2 title 'partial orders, a certificate (knowing the target)', \
     'docs/ask.csv' using 8:(strcol(3) eq 'demos1' && strcol(4) eq 'total' ? $6 : 1/0) with points pt 9 title 'total, after 1 demonstration', \
     'docs/ask.csv' using 8:(strcol(3) eq 'demos3' && strcol(4) eq 'partial' ? $6 : 1/0) with points pt 11 title 'partial, after 3 demonstrations'
