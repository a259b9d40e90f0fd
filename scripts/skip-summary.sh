#!/usr/bin/env bash
# Prints the checks the last test run skipped, from the log the tests append to
# (QSHAPE_SKIP_LOG, lines "<test><TAB><reason>", tests/support/skip.hpp): the count, then each
# reason with its tests.  Usage: scripts/skip-summary.sh LOG
set -euo pipefail
log="$1"
if [ ! -s "$log" ]; then
  echo "Skipped checks: none"
  exit 0
fi
echo "Skipped checks: $(wc -l < "$log")"
awk -F '\t' '{ if (!($2 in count)) order[++n] = $2; count[$2]++; tests[$2] = tests[$2] "\n      " $1 }
  END { for (k = 1; k <= n; k++) printf "  %d x %s:%s\n", count[order[k]], order[k], tests[order[k]] }' "$log"
