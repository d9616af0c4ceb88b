set terminal pngcairo size 900,560 enhanced font 'sans,10'
set key bottom right
set grid
set xlabel 'env steps'
set ylabel 'test return'
set output 'bench/results/team10_100k/report/curves_cn10.png'
set key bottom right
set title 'cn10 (3 seeds)'
plot 'bench/results/team10_100k/report/data/cn10_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/team10_100k/report/data/cn10_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/team10_100k/report/data/cn10_COVDN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 4 notitle, \
     'bench/results/team10_100k/report/data/cn10_COVDN.dat' using 1:2 with lines lw 2 lc 4 title 'COVDN'
unset output
set output 'bench/results/team10_100k/report/curves_pp10.png'
set key top left
set title 'pp10 (3 seeds)'
plot 'bench/results/team10_100k/report/data/pp10_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/team10_100k/report/data/pp10_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/team10_100k/report/data/pp10_COVDN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 4 notitle, \
     'bench/results/team10_100k/report/data/pp10_COVDN.dat' using 1:2 with lines lw 2 lc 4 title 'COVDN'
unset output
