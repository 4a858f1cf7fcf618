#!/usr/bin/env bash
# Regenerates docs/parameters.md from `keepaway3d params --markdown`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/build/src/apps/keepaway3d}"
{
  echo "# Parameters"
  echo
  echo "Every parameter of keepaway3d with its default, unit, meaning and source, as"
  echo "\`keepaway3d params --markdown\` prints it (regenerate this file with \`bash scripts/gen-params-doc.sh\`;"
  echo "a test fails when it is stale). Override any of them with \`--set key=value\` or \`--config FILE.toml\`"
  echo "(\`[vision]\` tables or dotted keys). \"ours\" marks our own choices; the reason is in the struct's"
  echo "comment in the source. Reference files are in the shared \`reference/\` folder: \`simspark-facts.md\`"
  echo "(SimSpark's source), \`simspark-measured.md\` (the real server, measured), \`tracking-facts.md\`,"
  echo "\`keepaway-facts.md\`."
  echo
  "$bin" params --markdown
} > "$root/docs/parameters.md"
