#!/usr/bin/env bash
# Regenerates every committed example report. Run from the repository root:
#   bash reports/regenerate.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
bin=target/release/aerostab
$bin analyze cases/baseline.json --wind 1 --json reports/baseline-U1.json > reports/baseline-U1.txt
$bin analyze cases/lar-c-symmetric.json --wind 3 --json reports/lar-c-symmetric-U3.json > reports/lar-c-symmetric-U3.txt
for case in cases/*.json; do
  $bin sweep "$case" --out "reports/$(basename "$case" .json)" > /dev/null
done
$bin compare cases/baseline.json cases/pitch-7deg.json cases/pitch-1deg.json --out reports/compare-pitch > /dev/null
$bin compare cases/baseline.json cases/tether-100m.json cases/tether-33m.json --out reports/compare-tether-length > /dev/null
$bin compare cases/baseline.json cases/cross-flow-0.28.json --out reports/compare-cross-flow-drag > /dev/null
$bin compare cases/baseline.json --set-variant relative:aerostat.added_mass.form=relative \
  --out reports/compare-added-mass-form > /dev/null
$bin simulate cases/baseline.json --wind 10 --out reports/simulate-baseline-U10 > reports/simulate-baseline-U10.txt
$bin simulate cases/baseline.json --wind 2 --perturb y=0.05 --duration 1500 --interval 0.5 \
  --out reports/simulate-baseline-U2-unstable > reports/simulate-baseline-U2-unstable.txt
$bin converge cases/baseline.json --wind 1 > reports/converge-baseline-U1.txt
$bin converge cases/baseline.json --wind 10 > reports/converge-baseline-U10.txt
$bin check cases/ > reports/check.txt
$bin scan cases/baseline.json --param aerostat.attachment.pitch_deg=-10:0:1 --wind 0:20:1 --jobs 2 \
  --out reports/scan-pitch-baseline > reports/scan-pitch-baseline.txt
$bin scan cases/lar-c-symmetric.json --param network.leash.length=11.1,33.3,100 --wind 0:6:0.5 --jobs 2 \
  --out reports/scan-leash-lar-c > reports/scan-leash-lar-c.txt
$bin compare cases/lar-c-symmetric.json --set-variant relative:aerostat.added_mass.form=relative \
  --wind 0:6:0.5 --out reports/compare-lar-c-added-mass-form > /dev/null
$bin simulate cases/lar-c-symmetric.json --wind 3 --duration 120 --interval 0.1 \
  --out reports/simulate-lar-c-U3 > reports/simulate-lar-c-U3.txt
$bin converge cases/lar-c-symmetric.json --wind 3 > reports/converge-lar-c-U3.txt
# Gust response (issue 14): where the thesis' inertial added-mass form is unstable at the
# speed (exit 1, the mode named), the relative form's response beside it, labelled.
$bin response cases/baseline.json --wind 10 --out reports/response-baseline-U10 > reports/response-baseline-U10.txt
$bin response cases/tether-100m.json --wind 6 --out reports/response-tether-100m-U6 \
  > reports/response-tether-100m-U6.txt || [ $? -eq 1 ]
$bin response cases/tether-100m.json --wind 6 --set aerostat.added_mass.form=relative \
  --out reports/response-tether-100m-U6-relative > reports/response-tether-100m-U6-relative.txt
$bin response cases/lar-b-symmetric.json --wind 6 --out reports/response-lar-b-symmetric-U6 \
  > reports/response-lar-b-symmetric-U6.txt
$bin response cases/lar-c-symmetric.json --wind 6 --out reports/response-lar-c-symmetric-U6 \
  > reports/response-lar-c-symmetric-U6.txt || [ $? -eq 1 ]
$bin response cases/lar-c-symmetric.json --wind 6 --set aerostat.added_mass.form=relative \
  --out reports/response-lar-c-symmetric-U6-relative > reports/response-lar-c-symmetric-U6-relative.txt
# Gust inertia (Froude–Krylov + added mass on the gust acceleration, RESPONSE.md section 2):
# both forms are reported — the set-B sphere and set C's hull with it on.
$bin response cases/lar-b-symmetric.json --wind 6 --set turbulence.gust_inertia=true \
  --out reports/response-lar-b-symmetric-U6-gust-inertia > reports/response-lar-b-symmetric-U6-gust-inertia.txt
$bin response cases/lar-c-symmetric.json --wind 6 --set aerostat.added_mass.form=relative \
  --set turbulence.gust_inertia=true --out reports/response-lar-c-symmetric-U6-relative-gust-inertia \
  > reports/response-lar-c-symmetric-U6-relative-gust-inertia.txt
# Winch control (issue 15). The thesis' gain sets (RESPONSE.md §6.3) beside the passive system
# and a stable set at U = 6 m/s, and the stable set's gust response beside the passive one: set B
# (sphere) symmetric and θ_ze = 60°; set C (Aeros) in the relative added-mass form (its inertial
# form is unstable passive at 6 m/s: leash.pendulum.cross, reports/response-lar-c-symmetric-U6.txt).
$bin compare cases/lar-b-symmetric.json --set-variant g_base:control.gains=g_base \
  --set-variant g_grid:control.gains=g_grid --set-variant g_high:control.gains=g_high \
  --set-variant kp0.5-ki0.1:control.kp=0.5,control.ki=0.1,control.kd=0 --wind 6 --at 6 --out reports/compare-gains-lar-b-symmetric-U6 > reports/compare-gains-lar-b-symmetric-U6.txt
$bin response cases/lar-b-symmetric.json --wind 6 --set control.kp=0.5 --set control.ki=0.1 --set control.kd=0 \
  --out reports/response-lar-b-symmetric-U6-kp0.5-ki0.1 > reports/response-lar-b-symmetric-U6-kp0.5-ki0.1.txt
$bin compare cases/lar-b-ze60-az0.json --set-variant g_base:control.gains=g_base \
  --set-variant g_grid:control.gains=g_grid --set-variant g_high:control.gains=g_high \
  --set-variant kp0.5-ki0.1:control.kp=0.5,control.ki=0.1,control.kd=0 --wind 6 --at 6 --out reports/compare-gains-lar-b-ze60-az0-U6 > reports/compare-gains-lar-b-ze60-az0-U6.txt
$bin response cases/lar-b-ze60-az0.json --wind 6 --set control.kp=0.5 --set control.ki=0.1 --set control.kd=0 \
  --out reports/response-lar-b-ze60-az0-U6-kp0.5-ki0.1 > reports/response-lar-b-ze60-az0-U6-kp0.5-ki0.1.txt
$bin compare cases/lar-c-symmetric.json --set aerostat.added_mass.form=relative --set-variant g_base:control.gains=g_base \
  --set-variant g_grid:control.gains=g_grid --set-variant g_high:control.gains=g_high \
  --set-variant ki0.05:control.kp=0,control.ki=0.05,control.kd=0 --wind 6 --at 6 --out reports/compare-gains-lar-c-symmetric-U6 > reports/compare-gains-lar-c-symmetric-U6.txt
$bin response cases/lar-c-symmetric.json --wind 6 --set aerostat.added_mass.form=relative --set control.kp=0 --set control.ki=0.05 --set control.kd=0 \
  --out reports/response-lar-c-symmetric-U6-ki0.05 > reports/response-lar-c-symmetric-U6-ki0.05.txt
$bin compare cases/lar-c-ze60-az0.json --set aerostat.added_mass.form=relative --set-variant g_base:control.gains=g_base \
  --set-variant g_grid:control.gains=g_grid --set-variant g_high:control.gains=g_high \
  --set-variant ki0.05:control.kp=0,control.ki=0.05,control.kd=0 --wind 6 --at 6 --out reports/compare-gains-lar-c-ze60-az0-U6 > reports/compare-gains-lar-c-ze60-az0-U6.txt
$bin response cases/lar-c-ze60-az0.json --wind 6 --set aerostat.added_mass.form=relative --set control.kp=0 --set control.ki=0.05 --set control.kd=0 \
  --out reports/response-lar-c-ze60-az0-U6-ki0.05 > reports/response-lar-c-ze60-az0-U6-ki0.05.txt
# The margins of a stable gain set and of the thesis' g_base, which loses stability with the
# ideal winch (the report says so and gives κ).
$bin margins cases/lar-b-symmetric.json --wind 6 --set control.kp=0.5 --set control.ki=0.1 --set control.kd=0 \
  --json reports/margins-lar-b-symmetric-U6-kp0.5.json > reports/margins-lar-b-symmetric-U6-kp0.5.txt
$bin margins cases/lar-b-symmetric.json --wind 6 --set control.gains=g_base \
  --json reports/margins-lar-b-symmetric-U6-g_base.json > reports/margins-lar-b-symmetric-U6-g_base.txt
# Margins against wind speed and latency (RESPONSE.md §8 "Reporting"): the stable sets, and the
# thesis' gain sets against τ_L at 6 m/s (unstable at every latency: the table says so).
$bin margins cases/lar-b-symmetric.json --wind 2:8:2 --latency 0:0.3:0.1 --set control.kp=0.5 --set control.ki=0.1 \
  --set control.kd=0 --out reports/margins-lar-b-symmetric-kp0.5-ki0.1 > reports/margins-lar-b-symmetric-kp0.5-ki0.1.txt
$bin margins cases/lar-c-symmetric.json --wind 2:6:2 --latency 0:0.3:0.1 --set aerostat.added_mass.form=relative \
  --set control.kp=0 --set control.ki=0.05 --set control.kd=0 --out reports/margins-lar-c-symmetric-relative-ki0.05 \
  > reports/margins-lar-c-symmetric-relative-ki0.05.txt
$bin margins cases/lar-b-symmetric.json --wind 6 --latency 0:0.3:0.1 --set control.gains=g_base \
  --out reports/margins-lar-b-symmetric-U6-g_base-latency > reports/margins-lar-b-symmetric-U6-g_base-latency.txt
$bin margins cases/lar-b-symmetric.json --wind 6 --latency 0:0.3:0.1 --set control.gains=g_high \
  --out reports/margins-lar-b-symmetric-U6-g_high-latency > reports/margins-lar-b-symmetric-U6-g_high-latency.txt
# Gain scans (worst damping, payload error rms, winch power rms; the stable region marked).
$bin scan cases/lar-b-symmetric.json --set control.gains=g_base --set control.kd=0 --param control.kp=0:1.5:0.25 \
  --param control.ki=0:0.3:0.1 --wind 6 --response --jobs 2 --out reports/scan-gains-lar-b-U6 > reports/scan-gains-lar-b-U6.txt
$bin scan cases/lar-b-symmetric.json --set control.gains=g_base --set control.kd=0 --set control.ki=0.1 \
  --param control.kp=0.25:1.5:0.25 --param control.latency=0:0.3:0.05 --wind 6 --response --jobs 2 \
  --out reports/scan-gains-latency-lar-b-U6 > reports/scan-gains-latency-lar-b-U6.txt
$bin scan cases/lar-c-symmetric.json --set aerostat.added_mass.form=relative --set control.gains=g_base \
  --set control.kd=0 --param control.kp=0:0.1:0.025 --param control.ki=0:0.1:0.025 --wind 6 --response --jobs 2 \
  --out reports/scan-gains-lar-c-relative-U6 > reports/scan-gains-lar-c-relative-U6.txt
$bin sweep cases/baseline.json --response --out reports/response-sweep-baseline > reports/response-sweep-baseline.txt
$bin simulate cases/baseline.json --wind 10 --turbulence --out reports/turbulence-mc-baseline-U10 \
  > reports/turbulence-mc-baseline-U10.txt
echo "reports regenerated"
