set terminal pngcairo size 900,560 enhanced font 'sans,10'
set key bottom right
set grid
set xlabel 'env steps'
set ylabel 'test return'
set output 'bench/results/table1_30k/curves_cn3.png'
set key bottom right
set title 'cn3 (3 seeds)'
plot 'bench/results/table1_30k/data/cn3_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/table1_30k/data/cn3_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/table1_30k/data/cn3_COMIX.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 2 notitle, \
     'bench/results/table1_30k/data/cn3_COMIX.dat' using 1:2 with lines lw 2 lc 2 title 'COMIX', \
     'bench/results/table1_30k/data/cn3_COVDN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 3 notitle, \
     'bench/results/table1_30k/data/cn3_COVDN.dat' using 1:2 with lines lw 2 lc 3 title 'COVDN', \
     'bench/results/table1_30k/data/cn3_FACMAC.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 4 notitle, \
     'bench/results/table1_30k/data/cn3_FACMAC.dat' using 1:2 with lines lw 2 lc 4 title 'FACMAC', \
     'bench/results/table1_30k/data/cn3_MADDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 5 notitle, \
     'bench/results/table1_30k/data/cn3_MADDPG.dat' using 1:2 with lines lw 2 lc 5 title 'MADDPG', \
     'bench/results/table1_30k/data/cn3_IDDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 6 notitle, \
     'bench/results/table1_30k/data/cn3_IDDPG.dat' using 1:2 with lines lw 2 lc 6 title 'IDDPG', \
     'bench/results/table1_30k/data/cn3_HPN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/table1_30k/data/cn3_HPN.dat' using 1:2 with lines lw 2 lc 7 title 'COMIX+HPN'
unset output
set output 'bench/results/table1_30k/curves_pp3.png'
set key top left
set title 'pp3 (3 seeds)'
plot 'bench/results/table1_30k/data/pp3_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/table1_30k/data/pp3_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/table1_30k/data/pp3_COMIX.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 2 notitle, \
     'bench/results/table1_30k/data/pp3_COMIX.dat' using 1:2 with lines lw 2 lc 2 title 'COMIX', \
     'bench/results/table1_30k/data/pp3_COVDN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 3 notitle, \
     'bench/results/table1_30k/data/pp3_COVDN.dat' using 1:2 with lines lw 2 lc 3 title 'COVDN', \
     'bench/results/table1_30k/data/pp3_FACMAC.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 4 notitle, \
     'bench/results/table1_30k/data/pp3_FACMAC.dat' using 1:2 with lines lw 2 lc 4 title 'FACMAC', \
     'bench/results/table1_30k/data/pp3_MADDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 5 notitle, \
     'bench/results/table1_30k/data/pp3_MADDPG.dat' using 1:2 with lines lw 2 lc 5 title 'MADDPG', \
     'bench/results/table1_30k/data/pp3_IDDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 6 notitle, \
     'bench/results/table1_30k/data/pp3_IDDPG.dat' using 1:2 with lines lw 2 lc 6 title 'IDDPG', \
     'bench/results/table1_30k/data/pp3_HPN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/table1_30k/data/pp3_HPN.dat' using 1:2 with lines lw 2 lc 7 title 'COMIX+HPN'
unset output
set terminal pngcairo size 1120,460 enhanced font 'sans,10'
set output 'bench/results/table1_30k/ablation.png'
set multiplot layout 1,2 title 'Ablation: COMIX, COMIX+HPN (PI), RDHNet (PI+RI)'
set key bottom right
set title 'cn3'
plot 'bench/results/table1_30k/data/cn3_COMIX.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 2 notitle, \
     'bench/results/table1_30k/data/cn3_COMIX.dat' using 1:2 with lines lw 2 lc 2 title 'COMIX', \
     'bench/results/table1_30k/data/cn3_HPN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/table1_30k/data/cn3_HPN.dat' using 1:2 with lines lw 2 lc 7 title 'COMIX+HPN', \
     'bench/results/table1_30k/data/cn3_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/table1_30k/data/cn3_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet'
set key top left
set title 'pp3'
plot 'bench/results/table1_30k/data/pp3_COMIX.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 2 notitle, \
     'bench/results/table1_30k/data/pp3_COMIX.dat' using 1:2 with lines lw 2 lc 2 title 'COMIX', \
     'bench/results/table1_30k/data/pp3_HPN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/table1_30k/data/pp3_HPN.dat' using 1:2 with lines lw 2 lc 7 title 'COMIX+HPN', \
     'bench/results/table1_30k/data/pp3_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/table1_30k/data/pp3_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet'
unset multiplot
unset output
