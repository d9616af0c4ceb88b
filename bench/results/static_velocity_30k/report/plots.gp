set terminal pngcairo size 900,560 enhanced font 'sans,10'
set key bottom right
set grid
set xlabel 'env steps'
set ylabel 'test return'
set output 'bench/results/static_velocity_30k/report/curves_cn3.png'
set title 'cn3 (3 seeds)'
plot 'bench/results/static_velocity_30k/report/data/cn3_RDHNet (relative vel.).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/static_velocity_30k/report/data/cn3_RDHNet (relative vel.).dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet (relative vel.)', \
     'bench/results/static_velocity_30k/report/data/cn3_COMIX.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 2 notitle, \
     'bench/results/static_velocity_30k/report/data/cn3_COMIX.dat' using 1:2 with lines lw 2 lc 2 title 'COMIX', \
     'bench/results/static_velocity_30k/report/data/cn3_HPN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 3 notitle, \
     'bench/results/static_velocity_30k/report/data/cn3_HPN.dat' using 1:2 with lines lw 2 lc 3 title 'COMIX+HPN'
unset output
set output 'bench/results/static_velocity_30k/report/curves_pp3.png'
set title 'pp3 (3 seeds)'
plot 'bench/results/static_velocity_30k/report/data/pp3_RDHNet (relative vel.).dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 1 notitle, \
     'bench/results/static_velocity_30k/report/data/pp3_RDHNet (relative vel.).dat' using 1:2 with lines lw 2 lc 1 title 'RDHNet (relative vel.)'
unset output
set terminal pngcairo size 560,460 enhanced font 'sans,10'
set output 'bench/results/static_velocity_30k/report/ablation.png'
set multiplot layout 1,1 title 'Ablation: COMIX, COMIX+HPN (PI), RDHNet (PI+RI)'
set title 'cn3'
plot 'bench/results/static_velocity_30k/report/data/cn3_COMIX.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 2 notitle, \
     'bench/results/static_velocity_30k/report/data/cn3_COMIX.dat' using 1:2 with lines lw 2 lc 2 title 'COMIX', \
     'bench/results/static_velocity_30k/report/data/cn3_HPN.dat' using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder lc 3 notitle, \
     'bench/results/static_velocity_30k/report/data/cn3_HPN.dat' using 1:2 with lines lw 2 lc 3 title 'COMIX+HPN'
unset multiplot
unset output
set terminal pngcairo size 1260,440 enhanced font 'sans,10'
set output 'bench/results/static_velocity_30k/report/latent_cn3.png'
set multiplot layout 1,3 title 'cn3: input of the head for 20 observations x 36 turns of the world, first two principal components (colour: observation)'
unset key
set palette rgbformulae 33,13,10
unset colorbox
set xlabel 'PC 1'
set ylabel 'PC 2'
set title 'RDHNet (relative vel.)'
plot 'bench/results/static_velocity_30k/runs/cn3_rdhnet_relative/seed1/latent_pca.dat' using 3:4:1 with points pt 7 ps 0.7 lc palette
set title 'COMIX'
plot 'bench/results/static_velocity_30k/runs/cn3_comix/seed0/latent_pca.dat' using 3:4:1 with points pt 7 ps 0.7 lc palette
set title 'COMIX+HPN'
plot 'bench/results/static_velocity_30k/runs/cn3_hpn/seed0/latent_pca.dat' using 3:4:1 with points pt 7 ps 0.7 lc palette
unset multiplot
unset output
set key bottom right
unset title
set xlabel 'env steps'
set ylabel 'test return'
