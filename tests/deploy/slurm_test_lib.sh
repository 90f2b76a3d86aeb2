# Shared by the Slurm tests (sourced): what they need, their throw-away cluster, the binaries.
# Needs $src (source dir) and $build (build dir).

# Exits 77 (skipped) without root, slurm-wlm and munge; under CI=true it fails instead.
slurm_test_require() {
  local missing="" tool
  for tool in slurmctld slurmd munged sbatch; do command -v "$tool" > /dev/null || missing+=" $tool"; done
  [[ $(id -u) -eq 0 ]] || missing+=" root"
  if [[ -n "$missing" ]]; then
    echo "$(basename "$0"): cannot run here (missing:$missing)"
    [[ "${CI:-}" == "true" ]] && exit 1
    exit 77
  fi
}

# Starts the local cluster in WORK/cluster (NODES nodes of CPUS CPUs), exports SLURM_CONF and
# links the three binaries into WORK/bin.
slurm_test_cluster() {
  local work=$1
  "$src/deploy/slurm/testing/local-cluster.sh" start "$work/cluster" "$2" "$3"
  eval "$("$src/deploy/slurm/testing/local-cluster.sh" env "$work/cluster")"
  mkdir -p "$work/bin"
  ln -sf "$build/cli/shepherd" "$work/bin/shepherd"
  ln -sf "$build/master/shepherd-master" "$work/bin/shepherd-master"
  ln -sf "$build/worker/shepherd-worker" "$work/bin/shepherd-worker"
}
