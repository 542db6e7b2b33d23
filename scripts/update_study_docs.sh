#!/usr/bin/env bash
# Writes docs/results/summary.md and fig4.png from docs/results/results.csv.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$root/build/devel/lib/grasp_in_clutter}
csv=$root/docs/results/results.csv
{
  echo "# Simulation study: summary"
  echo
  echo "$(($(wc -l < "$csv") - 1)) runs in \`results.csv\`; made by \`scripts/update_study_docs.sh\`."
  echo "Success: the run stopped with the target in the pre-grasp region and nothing off the table."
  echo "Grasped: of the successes, the closed gripper held the target. ± are 95% confidence half-widths."
  echo
  "$bin/experiment" --summary-only --out "$csv"
} > "$root/docs/results/summary.md"
/usr/bin/python3 "$root/scripts/plot_results.py" "$csv" "$root/docs/results/fig4.png"
