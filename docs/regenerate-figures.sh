#!/usr/bin/env bash
# Regenerates every figure in docs/img that comes from the dynamics (bifurcation diagrams, limit
# cycles, spectra, pairing, sensitivity, running stability, the sweep map) with the release build
# of this tree, and keeps each command's full output (CSV files and the tables printed) in OUT, so
# that the numbers quoted in README.md and docs/*.md can be checked against it.
#
#   bash docs/regenerate-figures.sh [OUT]        # OUT defaults to out/regenerated
#
# The contact-geometry figures (contact-*.png) do not depend on the dynamics and are left alone
# (`railhunt contact --out DIR` makes them). On a 2-core machine the whole run takes about ten
# minutes, most of it the sweep map and the sensitivity study.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/out/regenerated}"
img="$here/docs/img"
cd "$here"
cargo build --release --quiet
railhunt="$here/target/release/railhunt"
mkdir -p "$out"

# run NAME COMMAND...: the command's output files into OUT/NAME, what it prints into
# OUT/NAME/stdout.txt.
run() {
    local name="$1"
    shift
    mkdir -p "$out/$name"
    echo "railhunt $* --out $out/$name" >&2
    "$railhunt" "$@" --out "$out/$name" >"$out/$name/stdout.txt"
}

s1002="S1002-UIC60-1in40"

run critical-speed critical-speed --case all --format table
run bifurcation bifurcation --case all
for figure in bifurcation-no-aero bifurcation-lift bifurcation-crosswind bifurcation-straight; do
    cp "$out/bifurcation/$figure.png" "$img/$figure.png"
done
run limit-cycle limit-cycle --case no-aero --speed 280
cp "$out/limit-cycle/limit-cycle-no-aero-280.png" "$img/"
run spectrum spectrum --case no-aero --speed 280
cp "$out/spectrum/spectrum-no-aero-280-wheelset1.png" "$img/"

run s1002-critical-speed critical-speed --case all --pair "$s1002" --format table
run s1002-bifurcation bifurcation --case all --pair "$s1002"
for figure in bifurcation-no-aero bifurcation-lift bifurcation-crosswind bifurcation-straight; do
    cp "$out/s1002-bifurcation/$figure.png" "$img/s1002-$figure.png"
done
run s1002-limit-cycle limit-cycle --case no-aero --speed 480 --pair "$s1002"
cp "$out/s1002-limit-cycle/limit-cycle-no-aero-480.png" "$img/s1002-limit-cycle-no-aero-480.png"
run s1002-spectrum spectrum --case no-aero --speed 480 --pair "$s1002"
cp "$out/s1002-spectrum/spectrum-no-aero-480-wheelset1.png" \
    "$img/s1002-spectrum-no-aero-480-wheelset1.png"

run pairing pairing --format table
cp "$out/pairing/pairing.png" "$img/"
run sensitivity sensitivity --format table
cp "$out/sensitivity/sensitivity-linear.png" "$out/sensitivity/sensitivity-nonlinear.png" "$img/"

for spectrum in german-low german-high; do
    run "running-stability-$spectrum" running-stability --spectrum "$spectrum"
    cp "$out/running-stability-$spectrum/running-stability.png" \
        "$img/running-stability-$spectrum.png"
done

run sweep-crosswind-radius sweep examples/sweeps/crosswind-radius.toml
cp "$out/sweep-crosswind-radius/sweep.png" "$img/sweep-crosswind-radius.png"

echo "regenerated the figures in $img; every command's output is in $out" >&2
