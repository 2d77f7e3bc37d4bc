#!/usr/bin/env bash
# Test of cmake/install-dependencies.sh with stub system commands (dpkg-query, apt-get,
# apt-cache, id, sudo) on a PATH of its own: nothing on the machine is read or changed.
#   test_install_dependencies.sh <path to install-dependencies.sh>
set -uo pipefail
script="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
check() { # check <description> <condition...>
  local what="$1"; shift
  if "$@"; then echo "ok   - $what"; else echo "FAIL - $what"; fail=1; fi
}

stubs="$work/bin"
mkdir -p "$stubs" "$work/apt/sources.list.d"
# dpkg-query: packages listed in $work/installed are installed (catch2 as version 3.7.1).
cat >"$stubs/dpkg-query" <<'S'
#!/usr/bin/env bash
pkg="${!#}"
grep -qx "$pkg" "$HOSM_TEST_WORK/installed" 2>/dev/null || exit 1
case "$2" in *Version*) printf '3.7.1-0.4' ;; *) printf 'install ok installed' ;; esac
S
cat >"$stubs/apt-get" <<'S'
#!/usr/bin/env bash
echo "apt-get $*" >>"$HOSM_TEST_WORK/apt-calls"
S
cat >"$stubs/apt-cache" <<'S'
#!/usr/bin/env bash
exit 0
S
cat >"$stubs/id" <<'S'
#!/usr/bin/env bash
echo "$HOSM_TEST_UID"
S
cat >"$stubs/sudo" <<'S'
#!/usr/bin/env bash
exit 1
S
cat >"$stubs/dpkg" <<'S'
#!/usr/bin/env bash
case "$1" in --print-architecture) echo amd64 ;; --print-foreign-architectures) ;; esac
S
chmod +x "$stubs"/*
printf 'ID=debian\nVERSION_CODENAME=bookworm\n' >"$work/os-release"
# A deb822 source with an address of its own: the script must reuse it.
printf 'Types: deb\nURIs: http://mirror.example.invalid/debian\nSuites: bookworm bookworm-updates\nComponents: main\n' \
  >"$work/apt/sources.list.d/debian.sources"

run() { # run <uid> <args...>: stdout, stderr and status in $work/{out,err,rc}
  local uid="$1"; shift
  rm -f "$work/apt-calls"
  HOSM_TEST_WORK="$work" HOSM_TEST_UID="$uid" HOSM_OS_RELEASE="$work/os-release" \
    HOSM_APT_ETC="$work/apt" PATH="$stubs:$PATH" \
    bash "$script" "$@" >"$work/out" 2>"$work/err" </dev/null
  echo $? >"$work/rc"
}
lines() { wc -l <"$1" | tr -d ' '; }

base_list="$(bash "$script" --list)"
all_list="$(bash "$script" --all --list)"
check "--list names Eigen, Catch2 and CMake" grep -q libeigen3-dev <<<"$base_list"
check "--all --list adds the cross toolchains" grep -q gcc-arm-none-eabi <<<"$all_list"

# 1. Everything present: one line, status 0, no apt-get.
printf '%s\n' $base_list >"$work/installed"
run 0
check "all present: status 0" test "$(cat "$work/rc")" = 0
check "all present: one line" test "$(lines "$work/out")" = 1
check "all present: apt-get not called" test ! -e "$work/apt-calls"

# 2. Missing packages, not root, no usable sudo: one line on stderr, status 1, nothing changed.
printf 'cmake\n' >"$work/installed"
run 1000
check "no root, no sudo: status 1" test "$(cat "$work/rc")" = 1
check "no root, no sudo: one line" test "$(lines "$work/err")" = 1
check "no root, no sudo: nothing on stdout" test ! -s "$work/out"
check "no root, no sudo: the line says to run it as root" grep -q 'as root' "$work/err"
check "no root, no sudo: apt-get not called" test ! -e "$work/apt-calls"
check "no root, no sudo: no source written" test ! -e "$work/apt/sources.list.d/hosm-bookworm-backports.sources"

# 3. Missing Catch2 on bookworm, as root: backports from the configured source's address.
run 0
bp="$work/apt/sources.list.d/hosm-bookworm-backports.sources"
check "root: status 0" test "$(cat "$work/rc")" = 0
check "root: prints what it installs" grep -q 'installing .*catch2' "$work/out"
check "root: backports source written" test -f "$bp"
check "root: it reuses the configured URI" grep -qx 'URIs: http://mirror.example.invalid/debian' "$bp"
check "root: it names the bookworm-backports suite" grep -qx 'Suites: bookworm-backports' "$bp"
check "root: Catch2 comes from backports" grep -q -- '-t bookworm-backports.*catch2' "$work/apt-calls"

# 4. A one-line .list source instead of deb822.
rm -f "$work/apt/sources.list.d/"*
echo 'deb [arch=amd64] http://list.example.invalid/debian bookworm main' >"$work/apt/sources.list"
run 0
check "one-line .list: its URI is reused" grep -qx 'URIs: http://list.example.invalid/debian' "$bp"

# 5. An unknown option: status 2.
run 0 --bogus
check "unknown option: status 2" test "$(cat "$work/rc")" = 2

if [[ "$fail" == 0 ]]; then echo "install-dependencies.sh: all checks passed"; fi
exit "$fail"
