set terminal pngcairo size 900,560 enhanced font 'sans,10'
set key bottom right
set grid
set xlabel 'env steps'
set ylabel 'test return'
set output 'bench/results/actor_100k/report/curves_cn3.png'
set key bottom right
set title 'cn3 (3 seeds)'
plot 'bench/results/actor_100k/report/data/cn3_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/actor_100k/report/data/cn3_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/actor_100k/report/data/cn3_FACMAC.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 5 notitle, \
     'bench/results/actor_100k/report/data/cn3_FACMAC.dat' using 1:2 with lines lw 2 lc 5 title 'FACMAC', \
     'bench/results/actor_100k/report/data/cn3_MADDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 6 notitle, \
     'bench/results/actor_100k/report/data/cn3_MADDPG.dat' using 1:2 with lines lw 2 lc 6 title 'MADDPG', \
     'bench/results/actor_100k/report/data/cn3_IDDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/actor_100k/report/data/cn3_IDDPG.dat' using 1:2 with lines lw 2 lc 7 title 'IDDPG', \
     'bench/results/actor_100k/report/data/cn3_FACMAC (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#8c564b' notitle, \
     'bench/results/actor_100k/report/data/cn3_FACMAC (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#8c564b' title 'FACMAC+RDHNet', \
     'bench/results/actor_100k/report/data/cn3_MADDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#bcbd22' notitle, \
     'bench/results/actor_100k/report/data/cn3_MADDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#bcbd22' title 'MADDPG+RDHNet', \
     'bench/results/actor_100k/report/data/cn3_IDDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#e377c2' notitle, \
     'bench/results/actor_100k/report/data/cn3_IDDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#e377c2' title 'IDDPG+RDHNet', \
     'bench/results/actor_100k/report/data/cn3_FACMAC (MLP actor, disk).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#ff7f0e' notitle, \
     'bench/results/actor_100k/report/data/cn3_FACMAC (MLP actor, disk).dat' using 1:2 with lines lw 2 lc rgb '#ff7f0e' title 'FACMAC disk', \
     'bench/results/actor_100k/report/data/cn3_MADDPG (MLP actor, disk).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#2ca02c' notitle, \
     'bench/results/actor_100k/report/data/cn3_MADDPG (MLP actor, disk).dat' using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'MADDPG disk', \
     'bench/results/actor_100k/report/data/cn3_IDDPG (MLP actor, disk).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#17becf' notitle, \
     'bench/results/actor_100k/report/data/cn3_IDDPG (MLP actor, disk).dat' using 1:2 with lines lw 2 lc rgb '#17becf' title 'IDDPG disk'
unset output
set output 'bench/results/actor_100k/report/curves_cn7.png'
set key bottom right
set title 'cn7 (3 seeds)'
plot 'bench/results/actor_100k/report/data/cn7_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/actor_100k/report/data/cn7_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/actor_100k/report/data/cn7_FACMAC.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 5 notitle, \
     'bench/results/actor_100k/report/data/cn7_FACMAC.dat' using 1:2 with lines lw 2 lc 5 title 'FACMAC', \
     'bench/results/actor_100k/report/data/cn7_MADDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 6 notitle, \
     'bench/results/actor_100k/report/data/cn7_MADDPG.dat' using 1:2 with lines lw 2 lc 6 title 'MADDPG', \
     'bench/results/actor_100k/report/data/cn7_IDDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/actor_100k/report/data/cn7_IDDPG.dat' using 1:2 with lines lw 2 lc 7 title 'IDDPG', \
     'bench/results/actor_100k/report/data/cn7_FACMAC (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#8c564b' notitle, \
     'bench/results/actor_100k/report/data/cn7_FACMAC (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#8c564b' title 'FACMAC+RDHNet', \
     'bench/results/actor_100k/report/data/cn7_MADDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#bcbd22' notitle, \
     'bench/results/actor_100k/report/data/cn7_MADDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#bcbd22' title 'MADDPG+RDHNet', \
     'bench/results/actor_100k/report/data/cn7_IDDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#e377c2' notitle, \
     'bench/results/actor_100k/report/data/cn7_IDDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#e377c2' title 'IDDPG+RDHNet'
unset output
set output 'bench/results/actor_100k/report/curves_pp3.png'
set key top left
set title 'pp3 (3 seeds)'
plot 'bench/results/actor_100k/report/data/pp3_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/actor_100k/report/data/pp3_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/actor_100k/report/data/pp3_FACMAC.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 5 notitle, \
     'bench/results/actor_100k/report/data/pp3_FACMAC.dat' using 1:2 with lines lw 2 lc 5 title 'FACMAC', \
     'bench/results/actor_100k/report/data/pp3_MADDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 6 notitle, \
     'bench/results/actor_100k/report/data/pp3_MADDPG.dat' using 1:2 with lines lw 2 lc 6 title 'MADDPG', \
     'bench/results/actor_100k/report/data/pp3_IDDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/actor_100k/report/data/pp3_IDDPG.dat' using 1:2 with lines lw 2 lc 7 title 'IDDPG', \
     'bench/results/actor_100k/report/data/pp3_FACMAC (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#8c564b' notitle, \
     'bench/results/actor_100k/report/data/pp3_FACMAC (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#8c564b' title 'FACMAC+RDHNet', \
     'bench/results/actor_100k/report/data/pp3_MADDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#bcbd22' notitle, \
     'bench/results/actor_100k/report/data/pp3_MADDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#bcbd22' title 'MADDPG+RDHNet', \
     'bench/results/actor_100k/report/data/pp3_IDDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#e377c2' notitle, \
     'bench/results/actor_100k/report/data/pp3_IDDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#e377c2' title 'IDDPG+RDHNet', \
     'bench/results/actor_100k/report/data/pp3_FACMAC (RDHNet actor, critic).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#7f7f7f' notitle, \
     'bench/results/actor_100k/report/data/pp3_FACMAC (RDHNet actor, critic).dat' using 1:2 with lines lw 2 lc rgb '#7f7f7f' title 'FACMAC+RDHNet x2', \
     'bench/results/actor_100k/report/data/pp3_FACMAC (MLP actor, disk).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#ff7f0e' notitle, \
     'bench/results/actor_100k/report/data/pp3_FACMAC (MLP actor, disk).dat' using 1:2 with lines lw 2 lc rgb '#ff7f0e' title 'FACMAC disk', \
     'bench/results/actor_100k/report/data/pp3_MADDPG (MLP actor, disk).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#2ca02c' notitle, \
     'bench/results/actor_100k/report/data/pp3_MADDPG (MLP actor, disk).dat' using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'MADDPG disk', \
     'bench/results/actor_100k/report/data/pp3_IDDPG (MLP actor, disk).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#17becf' notitle, \
     'bench/results/actor_100k/report/data/pp3_IDDPG (MLP actor, disk).dat' using 1:2 with lines lw 2 lc rgb '#17becf' title 'IDDPG disk'
unset output
set output 'bench/results/actor_100k/report/curves_pp6.png'
set key top left
set title 'pp6 (3 seeds)'
plot 'bench/results/actor_100k/report/data/pp6_RDHNet.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/actor_100k/report/data/pp6_RDHNet.dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet', \
     'bench/results/actor_100k/report/data/pp6_FACMAC.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 5 notitle, \
     'bench/results/actor_100k/report/data/pp6_FACMAC.dat' using 1:2 with lines lw 2 lc 5 title 'FACMAC', \
     'bench/results/actor_100k/report/data/pp6_MADDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 6 notitle, \
     'bench/results/actor_100k/report/data/pp6_MADDPG.dat' using 1:2 with lines lw 2 lc 6 title 'MADDPG', \
     'bench/results/actor_100k/report/data/pp6_IDDPG.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 7 notitle, \
     'bench/results/actor_100k/report/data/pp6_IDDPG.dat' using 1:2 with lines lw 2 lc 7 title 'IDDPG', \
     'bench/results/actor_100k/report/data/pp6_FACMAC (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#8c564b' notitle, \
     'bench/results/actor_100k/report/data/pp6_FACMAC (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#8c564b' title 'FACMAC+RDHNet', \
     'bench/results/actor_100k/report/data/pp6_MADDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#bcbd22' notitle, \
     'bench/results/actor_100k/report/data/pp6_MADDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#bcbd22' title 'MADDPG+RDHNet', \
     'bench/results/actor_100k/report/data/pp6_IDDPG (RDHNet actor).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc rgb '#e377c2' notitle, \
     'bench/results/actor_100k/report/data/pp6_IDDPG (RDHNet actor).dat' using 1:2 with lines lw 2 lc rgb '#e377c2' title 'IDDPG+RDHNet'
unset output
