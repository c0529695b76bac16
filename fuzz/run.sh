#!/usr/bin/env bash
# Fuzz the case parser and scene builder for a bounded time: `fuzz/run.sh [SECONDS]`
# (default 300). Needs cargo-fuzz (`cargo install cargo-fuzz`); libFuzzer's flags need a
# nightly compiler, so on the stable toolchain this sets RUSTC_BOOTSTRAP=1. Optional in CI:
# `.ci/run` does not call it. Crashes land in fuzz/artifacts/case_parser/.
#
# The target reads a case as if it lay in tests/cases/good/ (see fuzz_targets/case_parser.rs),
# so the seeds' geometry files are found: the shipped and validation cases (their
# `../../geometry/` made relative to that folder), the good and bad test cases (every
# error the checks give), and seeds/ (a wave maker driven by a file, every wall and body in
# 3D, geometry files that are refused, overrides after a NUL byte). case.dict holds the
# schema's keys and choices.
set -euo pipefail
cd "$(dirname "$0")"
seconds=${1:-300}
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz
corpus=corpus/case_parser
mkdir -p "$corpus"
cp ../cases/*.yaml ../tests/cases/good/*.yaml seeds/*.yaml "$corpus"/
for f in ../tests/cases/bad/*.yaml; do
    cp "$f" "$corpus/bad_$(basename "$f")"
done
for f in ../validation/*/*.yaml; do
    sed 's#\.\./\.\./geometry/#../../../geometry/#g' "$f" >"$corpus/validation_$(basename "$f")"
done
RUSTC_BOOTSTRAP=1 cargo fuzz run case_parser "$corpus" -- \
    -dict=case.dict -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1
