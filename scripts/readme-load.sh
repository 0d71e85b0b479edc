#!/usr/bin/env bash
# Rewrites the README's computational-load tables from the commands that measure them: the x86
# table and the Cortex-M4F / Cortex-M0 tables with the verdict, all from one run of
#
#   cargo run --release -- bench --embedded EMBEDDED_JSON
#
# (the embedded tables and the verdict are that command's output as printed; the x86 table is
# its text table turned into Markdown, cell for cell). EMBEDDED_JSON is written beforehand by
# `cargo run -p xtask -- embedded --out target/embedded` (the default path).
#
#   scripts/readme-load.sh [EMBEDDED_JSON] [README]
#
# Defaults: target/embedded/embedded.json, README.md. The section between the lines
# `<!-- load: measured -->` and `<!-- end: load -->` is replaced, and the section between
# `<!-- section: per-arm-cores -->` and `<!-- end: per-arm-cores -->` ("The paper's question
# per arm": mean cycles per step of PD, PD+MBT, PD+FMT and the full law per arm on both cores,
# and the verdict) with embedded-per-arm.md beside EMBEDDED_JSON, which the xtask writes from
# the same measurement; nothing else is touched.
#
#   scripts/readme-load.sh --per-arm [EMBEDDED_JSON] [README]
#
# rewrites only the per-arm cores section (no x86 timing run).
set -euo pipefail
per_arm_only=false
if [ "${1:-}" = "--per-arm" ]; then per_arm_only=true; shift; fi
json=${1:-target/embedded/embedded.json}
readme=${2:-README.md}
[ -f "$json" ] || { echo "error: $json not found (run: cargo run -p xtask -- embedded --out target/embedded)" >&2; exit 2; }
if ! $per_arm_only; then
grep -q '^<!-- load: measured -->$' "$readme" && grep -q '^<!-- end: load -->$' "$readme" ||
  { echo "error: $readme has no <!-- load: measured --> ... <!-- end: load --> section" >&2; exit 2; }
out=$(mktemp)
section=$(mktemp)
trap 'rm -f "$out" "$section"' EXIT
cargo run --quiet --release -- bench --embedded "$json" >"$out"
{
  echo "<!-- load: measured -->"
  echo "x86 (\`cargo run --release -- bench --embedded $json\`; medians on this 2-core machine,"
  echo "operation counts by the counting scalar \`Counted\`, exact and platform-independent):"
  echo
  echo "| controller | ns/step f64 | ns/step f32 | × careful PD+MBT | flops | div | sqrt | transc. | compares |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
  # The text table: a 22-character label, then the numbers (see crates/cli/src/load/render.rs).
  awk '/^controller +ns f64/ {on=1; next} on && /^$/ {exit}
       on { label=substr($0, 1, 22); sub(/ +$/, "", label); split(substr($0, 23), f, /[ |]+/);
            n=0; for (i = 1; i <= length(f); i++) if (f[i] != "") v[++n]=f[i];
            printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", label, v[1], v[2], v[3], v[4], v[7], v[8], v[9], v[10] }' "$out"
  echo
  echo "Timings on this shared VM vary by up to ±30 % from run to run; the counts are exact."
  echo
  echo "Cortex-M4F and Cortex-M0, f32, in QEMU (\`cargo run -p xtask -- embedded --out target/embedded\`,"
  echo "then the same \`bench --embedded\`, which prints these tables and the verdict):"
  echo
  sed -n '/^Measured on embedded cores/,$p' "$out" | tail -n +3
  echo "<!-- end: load -->"
} >"$section"
awk -v sec="$section" '
  /^<!-- load: measured -->$/ { while ((getline l < sec) > 0) print l; skip=1; next }
  /^<!-- end: load -->$/ { skip=0; next }
  !skip { print }' "$readme" >"$readme.tmp"
mv "$readme.tmp" "$readme"
echo "rewrote the load section of $readme from $json"
fi
per_arm="$(dirname "$json")/embedded-per-arm.md"
[ -f "$per_arm" ] || { echo "error: $per_arm not found (written by the same xtask run)" >&2; exit 2; }
grep -q '^<!-- section: per-arm-cores -->$' "$readme" && grep -q '^<!-- end: per-arm-cores -->$' "$readme" ||
  { echo "error: $readme has no <!-- section: per-arm-cores --> ... <!-- end: per-arm-cores --> section" >&2; exit 2; }
awk -v sec="$per_arm" '
  /^<!-- section: per-arm-cores -->$/ { print; while ((getline l < sec) > 0) print l; skip=1; next }
  /^<!-- end: per-arm-cores -->$/ { skip=0; print; next }
  !skip { print }' "$readme" >"$readme.tmp"
mv "$readme.tmp" "$readme"
echo "rewrote the per-arm cores section of $readme from $per_arm"
