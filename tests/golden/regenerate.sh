#!/bin/sh
# Regenerate the golden `analyze --json` outputs compared by tests/golden.rs.
#
# Run it ONLY when a change of results is intended, and say in the commit message why the
# results changed (which physics, setting or numerics, and which fields moved by how much).
# A refactoring must not need it: tests/golden.rs must pass against the files as they are.
#
# Usage (from anywhere):  sh tests/golden/regenerate.sh
# It builds the release binary, then writes tests/golden/<case>_U<speed>.json for every
# shipped case (cases/*.json) at U = 0, 1, 5, 10, 20 m/s. The case path is passed relative
# to the repository root, so `provenance.case_file` is the same on every machine.
# The list of speeds must match SPEEDS in tests/golden.rs.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
cargo build --release --quiet
speeds="0 1 5 10 20"
rm -f tests/golden/*.json
for case in cases/*.json; do
    # Single-tether cases only (tests/golden.rs): network cases have their own tests.
    if grep -q '"network"' "$case"; then continue; fi
    name=$(basename "$case" .json)
    for u in $speeds; do
        ./target/release/aerostab analyze "$case" --wind "$u" \
            --json "tests/golden/${name}_U${u}.json" >/dev/null
    done
done
du -ch tests/golden/*.json | tail -n 1
