#!/usr/bin/env bash
# Runs `airground live` with the given arguments and samples its resident memory (VmRSS)
# every PERIOD seconds (default 10) into RSS_CSV (default live_rss.csv: t_s,rss_kb), then
# prints the growth after the first minute. Example (a 10-minute run, the video looped):
#   RSS_CSV=rss.csv live/tools/live_rss.sh build/airground live --source video.avi \
#       --realtime --loop --duration 600 --camera camera.xml --marker-size 0.2 --altitude 2
set -euo pipefail
period=${PERIOD:-10}
csv=${RSS_CSV:-live_rss.csv}
"$@" > /dev/null 2> "${csv%.csv}.stderr" &
pid=$!
start=$(date +%s.%N)
echo "t_s,rss_kb" > "$csv"
while kill -0 "$pid" 2> /dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' /proc/$pid/status 2> /dev/null || true)
  [[ -n "$rss" ]] && echo "$(echo "$(date +%s.%N) - $start" | bc),$rss" >> "$csv"
  sleep "$period"
done
wait "$pid"
awk -F, 'NR > 1 && $1 >= 60 && !first { first = $2 } NR > 1 { last = $2; if ($2 > max) max = $2 }
         END { printf "rss after 1 min %d kB, at end %d kB, max %d kB, growth after 1 min %d kB\n", first, last, max, max - first }' "$csv"
