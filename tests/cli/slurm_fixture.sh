#!/usr/bin/env bash
# The ctest fixture around the farm tests: `start` brings up scripts/slurm_local.sh's one-node cluster
# under ROOT unless it already runs, and remembers whether it did; `stop` stops it only then, so a
# cluster someone started by hand is left as it was. Skips (77) where slurm-wlm is not installed.
# Usage: slurm_fixture.sh start|stop SOURCE_DIR ROOT
set -euo pipefail
action=$1
source_dir=$2
export PACE_SLURM_ROOT=$3
marker=$PACE_SLURM_ROOT.started-by-ctest
case "$action" in
  start)
    command -v slurmctld >/dev/null && command -v munged >/dev/null || {
      echo "skip: slurm-wlm and munge are not installed (bash scripts/setup.sh installs them)"
      exit 77
    }
    if bash "$source_dir/scripts/slurm_local.sh" status >/dev/null; then
      echo "a cluster already runs under $PACE_SLURM_ROOT: using it, leaving it running"
      rm -f "$marker"
    else
      bash "$source_dir/scripts/slurm_local.sh" start
      touch "$marker"
    fi
    ;;
  stop)
    if [ -f "$marker" ]; then
      bash "$source_dir/scripts/slurm_local.sh" stop
      rm -f "$marker"
    else
      echo "the cluster under $PACE_SLURM_ROOT was not started by the tests: left running"
    fi
    ;;
  *)
    echo "usage: $0 start|stop SOURCE_DIR ROOT" >&2
    exit 2
    ;;
esac
