#!/usr/bin/env bash
# Installs what hosm needs on Debian 12 (bookworm) or Ubuntu 24.04 (noble), through apt-get
# and pip, from the sources this machine already has configured. The one list of packages:
# the README's two commands and .ci/run all call this script.
#
#   cmake/install-dependencies.sh            build, tests, examples, figures, benchmarks
#   cmake/install-dependencies.sh --all      also clang/clang-tidy (lint, fuzz), the ARM
#                                            cross toolchains and QEMU, Catch2 for arm64
#                                            (below), Doxygen, Python bindings' build
#                                            dependencies (what .ci/run uses)
#   cmake/install-dependencies.sh --list     print the package list and exit
#   cmake/install-dependencies.sh --python VENV_DIR
#                                            also create a venv from Debian's python3 at
#                                            VENV_DIR (if absent) and pip-install
#                                            python/requirements.txt into it
#
# Idempotent: when every package is present it installs nothing and prints one line.
# Catch2 v3 on Debian 12 comes from bookworm-backports. If that suite is not configured, the
# script adds it with the URI of the machine's own Debian source (deb822 .sources or one-line
# .list), so no mirror host is ever written by this repository.
# The cross-aarch64 preset needs Catch2 v3 built for arm64; Debian's libcatch2-dev:arm64
# conflicts with the amd64 one, so --all enables the arm64 architecture in dpkg and unpacks
# that package (apt-get download + dpkg-deb -x, not installed) into /opt/hosm-cross/aarch64,
# where cmake/toolchain-aarch64-linux-gnu.cmake looks for it.
# Run as root, or as a user who can use sudo. Otherwise it prints one line and exits 1,
# having changed nothing.
set -euo pipefail

group="base"
list_only=0
venv_dir=""
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  arg="${args[i]}"
  case "$arg" in
    --all) group="all" ;;
    --list) list_only=1 ;;
    --python)
      i=$((i + 1))
      venv_dir="${args[i]:-}"
      [[ -n "$venv_dir" ]] || { echo "install-dependencies.sh: --python needs a directory" >&2; exit 2; }
      ;;
    -h | --help) sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-dependencies.sh: unknown option '$arg' (use --all, --list, --python DIR or --help)" >&2; exit 2 ;;
  esac
done

# --- what hosm needs -------------------------------------------------------------------------
base_packages=(cmake ninja-build g++ libeigen3-dev libbenchmark-dev python3-matplotlib catch2)
all_packages=(clang clang-tidy libclang-rt-14-dev
  g++-aarch64-linux-gnu qemu-user
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  binutils-arm-none-eabi qemu-system-arm
  doxygen python3-dev python3-venv python3-pip)

packages=("${base_packages[@]}")
if [[ "$group" == all ]]; then
  packages+=("${all_packages[@]}")
elif [[ -n "$venv_dir" ]]; then
  packages+=(python3-dev python3-venv python3-pip)
fi
# Unpacked, not installed (--all): Catch2 v3 for the aarch64 cross build.
cross_prefix=/opt/hosm-cross/aarch64
cross_catch2=libcatch2-dev:arm64

# --python VENV_DIR: after the system packages, the Python ones (pip, into the venv only).
python_venv() {
  [[ -n "$venv_dir" ]] || return 0
  local here
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  if [[ ! -x "$venv_dir/bin/python" ]]; then
    echo "hosm dependencies: creating the venv $venv_dir (/usr/bin/python3)"
    /usr/bin/python3 -m venv "$venv_dir"
  fi
  "$venv_dir/bin/python" -m pip install -q --disable-pip-version-check -r "$here/python/requirements.txt"
  echo "hosm dependencies: python/requirements.txt installed in $venv_dir"
}

# HOSM_OS_RELEASE and HOSM_APT_ETC exist for the script's own test (tests/cmake/).
os_release="${HOSM_OS_RELEASE:-/etc/os-release}"
apt_etc="${HOSM_APT_ETC:-/etc/apt}"
if [[ -r "$os_release" ]]; then
  # shellcheck disable=SC1090
  . "$os_release"
fi
codename="${VERSION_CODENAME:-}"
distro="${ID:-}"

if [[ "$list_only" == 1 ]]; then
  printf '%s\n' "${packages[@]}"
  [[ "$group" == all ]] && echo "$cross_catch2 (unpacked into $cross_prefix)"
  exit 0
fi

# --- what is missing -------------------------------------------------------------------------
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }
# Catch2 from a Debian 12 machine must be v3 (bookworm itself has v2).
catch2_ok() {
  local v
  v="$(dpkg-query -W -f='${Version}' "$1" 2>/dev/null || true)"
  [[ -n "$v" ]] && dpkg --compare-versions "$v" ge 3
}

missing=()
for p in "${packages[@]}"; do
  if [[ "$p" == catch2 ]]; then catch2_ok catch2 || missing+=("$p")
  else installed "$p" || missing+=("$p"); fi
done

# The arm64 Catch2 counts as present when its package config is unpacked with a v3 version.
cross_catch2_ok() {
  [[ -r "$cross_prefix/usr/lib/cmake/Catch2/Catch2ConfigVersion.cmake" ]] &&
    grep -Eq 'PACKAGE_VERSION "3\.' "$cross_prefix/usr/lib/cmake/Catch2/Catch2ConfigVersion.cmake"
}
need_cross_catch2=0
if [[ "$group" == all ]] && ! cross_catch2_ok; then
  need_cross_catch2=1
  missing+=("$cross_catch2")
fi

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "hosm dependencies: all ${#packages[@]} packages are present ($group); nothing to install"
  python_venv
  exit 0
fi

# --- who may install -------------------------------------------------------------------------
if [[ "$(id -u)" -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  as_root=(sudo)
elif command -v sudo >/dev/null 2>&1 && [[ -t 0 ]]; then
  as_root=(sudo) # sudo will ask for the password
else
  echo "install-dependencies.sh: missing ${missing[*]}; run it as root (sudo $0 $*) to install them" >&2
  exit 1
fi

echo "hosm dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt_get() { "${as_root[@]}" apt-get "$@"; }

# --- bookworm-backports, from the machine's own Debian source --------------------------------
needs_backports=0
if [[ "$distro" == debian && "$codename" == bookworm ]]; then
  for p in "${missing[@]}"; do [[ "$p" == catch2* ]] && needs_backports=1; done
fi

debian_uri() {
  # The URI of a configured source that serves the bookworm suite: deb822 first, then .list.
  local f
  for f in "$apt_etc"/sources.list.d/*.sources; do
    [[ -r "$f" ]] || continue
    awk '
      function flush() { if (uri != "" && suite && enabled) { print uri; exit } uri = ""; suite = 0; enabled = 1 }
      BEGIN { enabled = 1 }
      /^[[:space:]]*$/ { flush(); next }
      tolower($1) == "uris:" { uri = $2 }
      tolower($1) == "suites:" { for (i = 2; i <= NF; i++) if ($i == "bookworm") suite = 1 }
      tolower($1) == "enabled:" && tolower($2) == "no" { enabled = 0 }
      END { flush() }
    ' "$f" | head -n1
  done | head -n1
  for f in "$apt_etc"/sources.list "$apt_etc"/sources.list.d/*.list; do
    [[ -r "$f" ]] || continue
    awk '$1 == "deb" { i = 2; if ($2 ~ /^\[/) { while ($i !~ /\]$/) i++; i++ } if ($(i + 1) == "bookworm") { print $i; exit } }' "$f"
  done | head -n1
}

backports_configured() { apt-cache policy 2>/dev/null | grep -Eq '(^|[ ,])(a|n)=bookworm-backports(,|$)'; }

apt_get update -qq
if [[ "$needs_backports" == 1 ]] && ! backports_configured; then
  uri="$(debian_uri | head -n1)"
  if [[ -z "$uri" ]]; then
    echo "install-dependencies.sh: no configured Debian source serves 'bookworm'; add bookworm-backports to apt's sources and run again" >&2
    exit 1
  fi
  echo "hosm dependencies: enabling bookworm-backports from the configured source $uri"
  printf 'Types: deb\nURIs: %s\nSuites: bookworm-backports\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' "$uri" |
    "${as_root[@]}" tee "$apt_etc"/sources.list.d/hosm-bookworm-backports.sources >/dev/null
  apt_get update -qq
fi

plain=() backported=()
for p in "${missing[@]}"; do
  if [[ "$p" == "$cross_catch2" ]]; then continue; fi
  if [[ "$needs_backports" == 1 && "$p" == catch2* ]]; then backported+=("$p"); else plain+=("$p"); fi
done
if [[ ${#plain[@]} -gt 0 ]]; then
  apt_get install -y -qq --no-install-recommends "${plain[@]}"
fi
if [[ ${#backported[@]} -gt 0 ]]; then
  apt_get install -y -qq --no-install-recommends -t bookworm-backports "${backported[@]}"
fi

# --- Catch2 v3 for arm64, unpacked for the aarch64 cross build ------------------------------
if [[ "$need_cross_catch2" == 1 ]]; then
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    echo "hosm dependencies: enabling the arm64 architecture in dpkg (for $cross_catch2)"
    "${as_root[@]}" dpkg --add-architecture arm64
    apt_get update -qq
  fi
  catch2_suite=()
  if [[ "$distro" == debian && "$codename" == bookworm ]]; then
    if ! backports_configured; then
      echo "install-dependencies.sh: $cross_catch2 needs bookworm-backports, which is not configured" >&2
      exit 1
    fi
    catch2_suite=(-t bookworm-backports)
  fi
  download_dir="$(mktemp -d)"
  chmod 755 "$download_dir"
  if id _apt >/dev/null 2>&1; then "${as_root[@]}" chown _apt "$download_dir"; fi # apt's download user
  (cd "$download_dir" && "${as_root[@]}" apt-get download -qq "${catch2_suite[@]}" "$cross_catch2")
  "${as_root[@]}" mkdir -p "$cross_prefix"
  "${as_root[@]}" dpkg-deb -x "$download_dir"/libcatch2-dev_*_arm64.deb "$cross_prefix"
  "${as_root[@]}" rm -rf "$download_dir"
  cross_catch2_ok || { echo "install-dependencies.sh: $cross_catch2 did not unpack a Catch2 3 into $cross_prefix" >&2; exit 1; }
  echo "hosm dependencies: unpacked $cross_catch2 into $cross_prefix"
fi
echo "hosm dependencies: installed ${missing[*]}"
python_venv
