#!/usr/bin/env bash
# The main job: set up, build (which generates the built-in mechanisms), print the evaluated rr
# model at a sample state, and run the adaptive-balancing study (table on stdout; CSV and SVG
# plots in out/).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
./build/tools/mechsim list
./build/tools/mechsim eval rr --q th1=0.3,th2=-0.7 --qd th1=1,th2=-0.5 --qdd th1=2,th2=1
./build/tools/mechgen_study
