# shellcheck shell=bash
# SPDX-License-Identifier: GPL-3.0-or-later
# What the scripts share; sourced from the repository root after setting log_prefix, the name
# their messages start with.
# shellcheck disable=SC2154 # log_prefix is the sourcing script's

# install_missing PACKAGE...: installs the Debian packages not installed yet. When every one is
# installed it touches nothing and needs no network.
install_missing() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "${log_prefix}: installing ${missing[*]}" >&2
  local SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# stage NAME COMMAND...: runs COMMAND and prints how long it took, and its exit status when it
# failed, so the CI budget (90 min on 2 cores) can be checked from the log; returns that status.
stage() {
  local name="$1" t0="$SECONDS"
  shift
  local rc=0
  "$@" || rc=$?
  echo "${log_prefix}: ${name} took $((SECONDS - t0)) s$([ "$rc" -eq 0 ] || echo ", FAILED (exit $rc)")" >&2
  return "$rc"
}
