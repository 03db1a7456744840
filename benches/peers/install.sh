#!/usr/bin/env sh
# Installs the external tools the benchmarks and the render check compare against or use
# (Debian/Ubuntu): glpsol (GLPK, exact and float simplex, for `cargo bench --bench region_lp`),
# lrs (lrslib, for `cargo bench --bench projection` and `lrs_projection_check.sh`) and
# rsvg-convert (to turn `certify-grasp render` SVG output into PNG), and GNU parallel (the
# shard recipe of examples/shards-parallel.sh and its test, tests/plan_parallel.rs).
# The benchmarks run without them and print "-" in the columns that need them.
set -eu
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
$SUDO apt-get update
$SUDO apt-get install -y glpk-utils lrslib librsvg2-bin parallel
glpsol --version | head -n 1
rsvg-convert --version
parallel --version | head -n 1
