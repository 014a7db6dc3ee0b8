#!/usr/bin/env bash
# PNG plots of a training run from its progress.csv (gnuplot):
#   return.png (true return vs env steps), d_loss.png, advantage_variance.png,
#   policy_grad_norm.png, q.png and critic_loss.png (sac, td3), reward_distribution.png (the
#   reward histogram at 4 points); a figure whose column the algorithm does not report is left out.
# Usage: scripts/plot_run.sh OUTPUT_DIR
set -euo pipefail
dir=${1:?usage: plot_run.sh OUTPUT_DIR}
csv="$dir/progress.csv"
[ -s "$csv" ] || { echo "plot_run: no $csv" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "plot_run: gnuplot is not installed (apt-get install gnuplot-nox)" >&2; exit 1; }

# Column numbers by name, so the plots follow the CSV whatever its column order.
col() { head -1 "$csv" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
steps=$(col env_steps)

# Histograms of 4 iterations (25, 50, 75, 100 % of the run) as "bin_centre count" blocks.
rows=$(($(wc -l < "$csv") - 1))
hist="$dir/.reward_hist.dat"
trap 'rm -f "$hist" "$dir"/.*.png.tmp' EXIT
awk -F, -v rows="$rows" -v cmin="$(col reward_min)" -v cmax="$(col reward_max)" -v h0="$(col hist_0)" \
    -v it="$(col iteration)" '
  NR == 1 { next }
  { r = NR - 1
    for (q = 1; q <= 4; q++) if (r == int((rows * q + 3) / 4)) {
      bins = NF - h0 + 1; w = ($cmax - $cmin) / bins
      printf "\"iteration %d\"\n", $it
      for (b = 0; b < bins; b++) printf "%.9g %s\n", $cmin + (b + 0.5) * w, $(h0 + b)
      printf "\n\n"
    } }' "$csv" > "$hist"

written=()
plot() {  # name column ylabel [logscale]
  [ -n "$2" ] || return 0  # a column this progress.csv does not have (an older run's)
  # A column without a finite value (the true return before any episode has ended) has nothing
  # to draw, nor has one that is zero throughout (a figure another kind of algorithm reports: a
  # discriminator's loss in a bc run) or, on a log scale, one without a positive value: no
  # figure, rather than gnuplot's error and an empty file.
  if ! awk -F, -v c="$2" -v logscale="${4:+1}" 'NR > 1 && $c + 0 == $c && $c !~ /inf|nan/ && (logscale ? $c > 0 : $c != 0) {
         found = 1; exit } END { exit !found }' "$csv"; then
    echo "plot_run: no $1.png: $csv has no value to plot in that column" >&2
    rm -f "$dir/$1.png"
    return 0
  fi
  gnuplot <<GP
set terminal pngcairo size 900,540
set output "$dir/.$1.png.tmp"
set datafile separator ","
set title "$3 vs env steps"
set xlabel "env steps"
set ylabel "$3"
set grid
${4:-}
plot "$csv" every ::1 using $steps:$2 with lines lw 2 notitle
GP
  mv "$dir/.$1.png.tmp" "$dir/$1.png"  # written whole or not at all
  written+=("$1")
}
plot return "$(col true_return)" "true return (mean of the last episodes)"
plot d_loss "$(col d_loss)" "discriminator loss (BCE part)"
plot advantage_variance "$(col advantage_variance)" "advantage variance" "set logscale y"
plot policy_grad_norm "$(col policy_grad_norm)" "policy gradient norm (before clipping)" "set logscale y"
plot q "$(col q1)" "Q of critic 1 (mean on the update batches)"
plot critic_loss "$(col critic_loss)" "the critics' squared TD error" "set logscale y"

gnuplot <<GP
set terminal pngcairo size 900,540
set output "$dir/.reward_distribution.png.tmp"
set title "training-reward distribution over the rollout"
set xlabel "reward"
set ylabel "samples"
set grid
set style data linespoints
plot for [i=0:3] "$hist" index i using 1:2 lw 2 title columnheader(1)
GP
mv "$dir/.reward_distribution.png.tmp" "$dir/reward_distribution.png"
written+=(reward_distribution)
echo "plot_run: wrote $(printf "$dir/%s.png " "${written[@]}")"
