#!/usr/bin/env bash
# Installs every Debian 12 package Shepherd needs to build, test and run (as root, or via sudo).
# Usage: scripts/install-deps.sh [--with-extras]
#   --with-extras  also the tools of the optional tests: irace (R), Chromium, Slurm, and
#                  Graphviz (the README's `dot` command, run by scripts/readme_check.sh) and
#                  poppler-utils (pdftoppm, pdffonts: to look inside the report's PDF figures).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbox2d-dev
  libzmq3-dev cppzmq-dev
  libprotobuf-dev protobuf-compiler
  libabsl-dev
  libspdlog-dev libfmt-dev
  libcli11-dev
  libsqlite3-dev
  libboost-math-dev libcpp-httplib-dev libgraphviz-dev libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
extras=(r-cran-irace slurm-wlm munge clang libclang-rt-14-dev chromium graphviz poppler-utils)
if [[ "${1:-}" == "--with-extras" ]]; then
  packages+=("${extras[@]}")
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
