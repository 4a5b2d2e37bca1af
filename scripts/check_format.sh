#!/bin/bash
# Checks that the C++ sources follow .clang-format (clang-format-14, Debian 12's; the tree was
# formatted once with it). scripts/test.sh runs it in CI (CI=true) and with YS_CHECK_FORMAT=1, and
# then installs clang-format-14 if it is missing; a user's plain test run skips it (a style check,
# not a test of the physics). Exit 1 lists the files that would change.
#   YS_CHECK_FORMAT=1 scripts/check_format.sh
#   clang-format-14 -i FILE...        (formats them)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${YS_CHECK_FORMAT:-0}" != 1 ] && [ "${CI:-}" != true ]; then
  echo "check_format: skipped (runs in CI, or with YS_CHECK_FORMAT=1)"
  exit 0
fi
if ! command -v clang-format-14 >/dev/null; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  echo "check_format: installing clang-format-14"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    clang-format-14 >/dev/null
fi
cf=$(command -v clang-format-14)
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
