#!/bin/bash
# Bad input gets exit code 2 and one clear error line naming the key, value and allowed range.
# usage: bad_input.sh path/to/yieldscale
set -u
ys=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
check() {  # expected-substring, args...
  local want=$1; shift
  local err rc
  err=$("$ys" "$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 2 ] || [[ "$err" != *"$want"* ]]; then
    echo "FAIL: yieldscale $* -> rc=$rc, stderr: $err (wanted rc=2 and '$want')"; fails=$((fails+1))
  else
    echo "ok: $* -> $err"
  fi
}
check "key 'L' = 1 is not allowed (allowed: integer, 2 <= L <= 4096)" trial --L 1
check "key 'sigma' = -0.1 is not allowed (allowed: real, 0 <= sigma <= 10)" trial --sigma -0.1
check "key 'kappa' = 0 is not allowed (allowed: real, 1 <= kappa" trial --kappa 0
check "key 'dim' = 4 is not allowed" trial --dim 4
check "unknown option '--sigam' (did you mean '--sigma'?)" trial --sigam 0.1
check "key 'L' = 'ten' is not an integer (allowed" trial --L ten
check "nosuch.toml: cannot read the configuration file" trial nosuch.toml
printf 'sigma = 0.1\nkapa = 100\n' > "$tmp/typo.toml"
check "typo.toml: unknown key 'kapa' (did you mean 'kappa'?)" trial "$tmp/typo.toml"
printf 'L = 10.5\n' > "$tmp/type.toml"
check "key 'L' = 10.5 is not an integer" trial "$tmp/type.toml"
printf 'sigma = "high"\n' > "$tmp/str.toml"
check "key 'sigma' = 'high' is not allowed (allowed: real" trial "$tmp/str.toml"
printf 'sigma = [0.1\n' > "$tmp/syntax.toml"
check "TOML syntax error" trial "$tmp/syntax.toml"
check "drag_scaling' = 'volume' is not allowed (allowed: one of 'uniform' 'diameter' 'mass')" trial --drag_scaling volume
check "key 'fluid_height' = 7.5 applies only to geometry = 'riverbed'" trial --fluid_height 7.5
check "key 'fluid_height' = 0 is not allowed (allowed: real, 0 < fluid_height" trial --geometry riverbed --fluid_height 0
check "key 'fluid_origin' = 0.5 applies only to geometry = 'riverbed'" trial --fluid_origin 0.5
check "key 'fluid_origin' = 6 must be below 'fluid_height' = 5" trial --geometry riverbed --fluid_origin 6
check "unknown command 'trail' (did you mean 'trial'?)" trail
check "cannot open snapshot '$tmp/none.extxyz'" trial --from-snapshot "$tmp/none.extxyz"
check "option '--snapshot-every' = '-3' is not allowed" trial --snapshot-every -3
printf '3\nnot an extxyz header\n' > "$tmp/bad.extxyz"
check "bad.extxyz" trial --from-snapshot "$tmp/bad.extxyz"
check "no campaign database given" analyze
check "$tmp/none.db: no such campaign database" analyze "$tmp/none.db"
check "unknown option '--jbos'" campaign run "$tmp/typo.toml" --jbos 2
# CSV input (analysis/csv_input.hpp): file:line, column and value; nothing written.
printf 'dim,L,sigma,gamma_ms,censored\n2,10,0.1,0.5,0\n2,ten,0.1,0.5,0\n' > "$tmp/bad.csv"
check "bad.csv:3: column 'L' = 'ten' is not allowed (allowed: integer" analyze "$tmp/bad.csv"
if [ -e "$tmp/bad_analysis" ]; then echo "FAIL: analyze of a bad CSV wrote $tmp/bad_analysis"; fails=$((fails+1)); fi
printf 'dim,L,sigma,gama_ms,censored\n' > "$tmp/typo.csv"
check "typo.csv:1: the header lacks column 'gamma_ms' (required: dim, L, sigma, gamma_ms, censored); did you mean 'gamma_ms' for 'gama_ms'?" analyze "$tmp/typo.csv"
check "$tmp/none.csv: no such CSV file" analyze "$tmp/none.csv"
check "--seed 'x' is not allowed" analyze "$tmp/bad.csv" --seed x
check "--covariance 'full' is not allowed (allowed: paired, diagonal, or paired:SCALE" analyze "$tmp/bad.csv" --covariance full
check "--covariance 'paired:2' is not allowed (allowed: paired, diagonal, or paired:SCALE with 0 <= SCALE <= 1)" analyze "$tmp/bad.csv" --covariance paired:2
echo "$(( 25 - fails )) passed, $fails failed"
[ $fails -eq 0 ]
