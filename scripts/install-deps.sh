#!/usr/bin/env bash
# Installs battswarm's Debian 12 packages with apt-get; skips what is already installed.
# Usage: scripts/install-deps.sh [GROUP...]. With no group it installs what the build, the tests
# (chromium for the browser tests of `battswarm view`, python3-jsonschema for the test of
# `battswarm show --schema`) and the figures need. Optional groups,
# installed only on request:
#   slurm   Debian's slurm-wlm (slurmctld, slurmd, sbatch) and munge, for the live Slurm test
#           (tests/slurm/live_test.sh); no daemon starts by itself.
#   fuzz    clang-14 and its runtime with libFuzzer, for scripts/fuzz.sh.
set -euo pipefail
PACKAGES=(build-essential cmake pkg-config git
          libode-dev libosmesa6-dev libopencv-dev libeigen3-dev libyaml-cpp-dev
          libbenchmark-dev libgtest-dev libcairo2-dev ffmpeg fonts-dejavu-core
          libavcodec-dev libavformat-dev libswscale-dev nodejs chromium
          python3-jsonschema python3-yaml)
PACKAGES+=(libnlopt-dev)  # NLopt: the derivative-free search of `battswarm tune`
# npm: the build installs three.js for `battswarm view` with it; a nodejs that bundles its own
# npm (and conflicts with Debian's) already has one
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)
for group in "$@"; do
  case "$group" in
    slurm) PACKAGES+=(slurm-wlm munge) ;;
    fuzz) PACKAGES+=(clang-14 libclang-rt-14-dev) ;;
    *) echo "install-deps: unknown group '$group' (expected: slurm, fuzz)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
# another apt-get running (a second install-deps on a shared machine) is waited for, not an error
LOCK=(-o DPkg::Lock::Timeout=300)
$SUDO apt-get "${LOCK[@]}" update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get "${LOCK[@]}" install -y -q --no-install-recommends "${missing[@]}"
