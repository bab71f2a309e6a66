#!/usr/bin/env bash
# Debian packages `make fuzz` needs besides scripts/install-deps.sh: clang 14 with libFuzzer and
# the sanitizer runtimes (libclang-rt-14-dev), and LLVM's OpenMP for clang (libomp-14-dev).
set -euo pipefail
bash "$(dirname "$0")/install-deps.sh"
pkgs=(clang-14 libclang-rt-14-dev libomp-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "bastion: installing missing Debian packages for fuzzing: ${missing[*]}"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
