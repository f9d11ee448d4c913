#!/usr/bin/env bash
# Re-records the golden traces (traces/README.md) with the current firmware.
# Run after an intended change of the firmware's outputs, review the replay
# report of the old traces first, then commit the new ones with the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/bin}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/c30lab" run host/experiments/scara_pid_vs_adaptive_5kg.toml -q --no-plots -o "$out/run"
root=$(pwd)
for c in adaptive pid; do
  cp "$out/run/$c/mailbox.log" "traces/scara_${c}_5kg_A.log"
  # The sidecar names the log it belongs to: rewrite that name.
  sed -e "s/\"mailbox.log\"/\"scara_${c}_5kg_A.log\"/" -e "s|\"$root/|\"|" "$out/run/$c/mailbox.json" > "traces/scara_${c}_5kg_A.json"
done
echo "recorded: traces/scara_adaptive_5kg_A.{log,json} traces/scara_pid_5kg_A.{log,json}"
