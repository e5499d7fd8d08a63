#!/usr/bin/env bash
# Installs every Debian package mechgen needs, when one is missing.
# Idempotent: when all are present it only checks (well under a second).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libginac-dev libcln-dev          # computer algebra (generator only)
  libeigen3-dev                    # numerics (runtime)
  libyaml-cpp-dev                  # mechanism descriptions
  libkainjow-mustache-dev          # templates of the emitted code
  libcli11-dev                     # command lines
  nlohmann-json3-dev               # JSON output
  libboost-dev                     # Boost.Odeint (header-only)
  nettle-dev                       # SHA-256 (mechsim's cache of compiled descriptions)
  libgtest-dev libgmock-dev        # tests
  libbenchmark-dev                 # benchmarks
  jq                               # the benchmark table (scripts/bench.sh)
  libmujoco-dev                    # independent engine, tests only
  gnuplot-nox                      # plots of mechsim simulate --plot and the study
  clang-14 libclang-rt-14-dev      # libFuzzer harnesses (scripts/fuzz.sh)
  pandoc texlive-latex-base texlive-latex-recommended texlive-fonts-recommended lmodern
                                   # the derivation reports converted to PDF and HTML (tests)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "bootstrap: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
