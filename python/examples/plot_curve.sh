#!/usr/bin/env bash
# usage: python/examples/plot_curve.sh curve.csv out.png   the example's learning curve (gnuplot)
set -euo pipefail
csv="$1"; png="$2"
gnuplot <<GP
set terminal pngcairo size 800,480 noenhanced
set output "$png"
set datafile separator ","
set key bottom right
set xlabel "simulated training hours"
set ylabel "episode length, s (moving average of 200 episodes)"
set grid
plot "$csv" using 1:2 skip 1 with lines lw 2 title "linear Sarsa(0) in Python (AEC env)", \
     "$csv" using 1:3 skip 1 with lines dt 2 lw 2 title "random", \
     "$csv" using 1:4 skip 1 with lines dt 3 lw 2 title "always-hold"
GP
