#!/usr/bin/env bash
# Installs the Shepherd Debian package (scripts/package.sh) on Slurm nodes: one task a node runs
# `apt-get install` of the .deb (which pulls the Debian 12 libraries its Depends line names), then
# checks that the three programs run there. The nodes must be Debian 12 with apt and root (or
# passwordless sudo) for job steps; elsewhere install the .deb with the cluster's own tooling.
#
#   install-package.sh [--nodes N] [--partition P] [--nodelist LIST] DEB
#
# DEB must be on storage every node reads. Prints one line a node: its name and the installed
# version. Afterwards the recipes find the programs on PATH (/usr/bin): pass --bin-dir /usr/bin
# to submit.sh when a build tree sits beside the recipe (it prefers the build tree).
set -euo pipefail

nodes=1 partition="" nodelist=""
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --nodes) nodes=$2; shift 2 ;;
    --partition) partition=$2; shift 2 ;;
    --nodelist) nodelist=$2; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "install-package.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) break ;;
  esac
done
[[ $# -eq 1 ]] || { echo "install-package.sh: expected one DEB (see --help)" >&2; exit 2; }
[[ "$nodes" =~ ^[1-9][0-9]*$ ]] || { echo "install-package.sh: --nodes must be a positive integer, not '$nodes'" >&2; exit 2; }
deb=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
[[ -f "$deb" ]] || { echo "install-package.sh: no such file '$1'" >&2; exit 2; }
dpkg-deb -f "$deb" Package 2>/dev/null | grep -qx shepherd ||
  { echo "install-package.sh: '$1' is not the shepherd package" >&2; exit 2; }

sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo -n"
srun --nodes="$nodes" --ntasks-per-node=1 ${partition:+--partition="$partition"} ${nodelist:+--nodelist="$nodelist"} \
  bash -c "export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get install -y -qq --no-install-recommends '$deb' > /dev/null &&
    shepherd --help > /dev/null && shepherd-master --help > /dev/null && shepherd-worker --help > /dev/null &&
    echo \"\$(hostname): shepherd \$(dpkg-query -W -f='\${Version}' shepherd)\""
