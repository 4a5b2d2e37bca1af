#!/bin/bash
# --help on every subcommand prints that subcommand's usage on stdout and exits 0; `help CMD`
# prints the same; repeated options and stray arguments are refused with exit 2; the committed
# man page (docs/yieldscale.1) is what `yieldscale help --man` prints, and the key block of
# docs/configuration.md (its first ``` block) is what `yieldscale keys` prints.
# usage: help.sh path/to/yieldscale path/to/docs/yieldscale.1 [path/to/docs/configuration.md]
set -u
ys=$1 man=$2 conf=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 n=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
usage_ok() {  # command-name, args...
  local name=$1; shift
  local out rc; n=$((n+1))
  out=$("$ys" "$@" 2>"$tmp/err"); rc=$?
  if [ $rc -ne 0 ] || [[ "$out" != "usage: yieldscale $name"* ]]; then
    fail "yieldscale $* -> rc=$rc, stdout: ${out:0:120} stderr: $(cat "$tmp/err")"
  else echo "ok: $* -> ${out%%$'\n'*}"; fi
}
refused() {  # expected-substring, args...
  local want=$1; shift
  local err rc; n=$((n+1))
  err=$("$ys" "$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 2 ] || [[ "$err" != *"$want"* ]]; then
    fail "yieldscale $* -> rc=$rc, stderr: $err (wanted rc=2 and '$want')"
  else echo "ok: $* -> $err"; fi
}
for c in trial campaign analyze report demo keys version help; do
  usage_ok "$c" "$c" --help
  usage_ok "$c" help "$c"
done
usage_ok campaign campaign run --help
usage_ok campaign campaign status -h
usage_ok campaign campaign export x.db --format csv --help
usage_ok trial trial --L 4 --help
# `yieldscale --help` lists every command that has a help entry.
list=$("$ys" --help)
for c in trial campaign analyze report demo keys version help; do
  n=$((n+1)); [[ "$list" == *"  $c "* ]] || fail "--help does not list $c"
done
refused "option '--L' given twice ('4' and '5')" trial --L 4 --L 5
refused "option '--L' given twice" trial --L=4 --L 5
refused "option '--quiet' given twice" trial --quiet --quiet
refused "option '--jobs' given twice" campaign run x.toml --jobs 1 --jobs 2
refused "option '-o' given twice" analyze x.db -o a -o b
refused "'keys' takes no arguments (got 'extra')" keys extra
refused "'version' takes no arguments" version extra
refused "help: unknown command 'trail' (did you mean 'trial'?)" help trail
# An unknown subcommand exits 2 whatever follows it (it used to print the campaign help, exit 0).
refused "unknown campaign command 'nosuch' (did you mean" campaign nosuch --help
refused "unknown campaign command 'statsu' (did you mean 'status'?)" campaign statsu -h
printf 'name = "c"\ndim = 2\nL = [4]\nsigma = [0.1]\ntrials = 2\nseed = 1\n' > "$tmp/c.toml"
out=$("$ys" campaign status "$tmp/c.toml" 2>&1); rc=$?; n=$((n+1))
if [ $rc -ne 0 ] || [[ "$out" != *"does not exist yet"*"0/2 done"* ]]; then
  fail "campaign status of a campaign not run yet -> rc=$rc: $out"
else echo "ok: campaign status (no database) -> $out"; fi
n=$((n+1))
if ! diff <("$ys" help --man) "$man" > "$tmp/man.diff"; then
  fail "docs/yieldscale.1 differs from 'yieldscale help --man' (regenerate it): $(head -5 "$tmp/man.diff")"
fi
if [ -n "$conf" ]; then
  n=$((n+1))
  if ! diff <(awk '/^```$/ {if (f) exit; f = 1; next} f' "$conf") <("$ys" keys) > "$tmp/conf.diff"; then
    fail "the key block of $conf differs from 'yieldscale keys' (paste it there): $(head -5 "$tmp/conf.diff")"
  fi
fi
if command -v groff >/dev/null 2>&1; then
  n=$((n+1))
  groff -man -Tutf8 -P-cbou -ww "$man" > "$tmp/man.txt" 2> "$tmp/groff.err" || fail "groff failed"
  [ -s "$tmp/groff.err" ] && fail "groff warnings: $(head -3 "$tmp/groff.err")"
  grep -q "CONFIGURATION KEYS" "$tmp/man.txt" || fail "man page lacks the keys"
fi
echo "$(( n - fails )) passed, $fails failed"
[ $fails -eq 0 ]
