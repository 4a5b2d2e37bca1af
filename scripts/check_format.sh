#!/bin/bash
# Checks that the C++ sources follow .clang-format (clang-format-14, Debian 12's). Off until the
# lead has reformatted the tree once: scripts/test.sh runs it only with YS_CHECK_FORMAT=1 (turn it
# on there, or in .ci/run, after that commit). Exit 1 lists the files that would change.
#   scripts/check_format.sh            (exits 0 with a note while off)
#   YS_CHECK_FORMAT=1 scripts/check_format.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${YS_CHECK_FORMAT:-0}" != 1 ]; then
  echo "check_format: off (YS_CHECK_FORMAT=1 turns it on)"
  exit 0
fi
cf=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$cf" ]; then
  echo "check_format: clang-format-14 not found (apt-get install clang-format-14)" >&2
  exit 1
fi
bad=()
while IFS= read -r f; do
  "$cf" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'bench/*.cpp' \
                      'validation/*.cpp' 'python/*.cpp')
if [ ${#bad[@]} -gt 0 ]; then
  printf 'check_format: not formatted: %s\n' "${bad[@]}" >&2
  echo "check_format: run $cf -i on them" >&2
  exit 1
fi
echo "check_format: ok"
