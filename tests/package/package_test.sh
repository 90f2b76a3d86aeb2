#!/usr/bin/env bash
# The Debian package on a clean root: builds the .deb of this build tree with CPack, installs
# it with dpkg into a throw-away root (its own instdir and admindir, the admindir holding a copy
# of this machine's package database so that dpkg checks the Depends line against Debian 12's
# installed packages), then runs the installed programs:
#   - every shared library a program links directly belongs to a package the Depends line
#     names (so a node that installs the package with apt gets every library), none is missing;
#   - shepherd --help, shepherd-master --help, shepherd-worker --help;
#   - shepherd simulate --scenario herding-c2 --seed 1 --json gives the build tree's answer
#     byte for byte;
#   - a tiny Evo-cMy job through the installed master and worker, from the installed job file's
#     folder, finishes.
# The machine's own dpkg database and /usr are never touched.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
fail() { echo "package_test: FAIL: $*" >&2; exit 1; }
for tool in cpack dpkg dpkg-deb dpkg-shlibdeps readelf; do
  command -v "$tool" > /dev/null || { echo "package_test: $tool missing; skipped"; exit 77; }
done

tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT

# 1. The package.
(cd "$build" && cpack -G DEB -B "$tmp/out" > "$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack"; }
deb=$(ls "$tmp"/out/shepherd_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "package_test: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB; Depends: $depends"
declared=$(sed 's/([^)]*)//g; s/|/,/g; s/ //g' <<< "$depends" | tr ',' '\n' | sort -u)
for p in libzmq5 libprotobuf32 libsqlite3-0 libgvc6 libc6 libstdc++6; do
  grep -qxF "$p" <<< "$declared" || fail "Depends lacks $p"
done

# 2. dpkg -i into a clean root, against a copy of this machine's package database.
root=$tmp/root admin=$tmp/admin
mkdir -p "$root" "$admin/info" "$admin/updates" "$admin/triggers"
cp /var/lib/dpkg/status "$admin/status"
touch "$admin/available"
dpkg --force-not-root --force-script-chrootless --instdir="$root" --admindir="$admin" \
  --log=/dev/null -i "$deb" > "$tmp/dpkg.log" 2>&1 || { cat "$tmp/dpkg.log"; fail "dpkg -i"; }
dpkg-query --admindir="$admin" -W -f='${Status}\n' shepherd | grep -q "install ok installed" ||
  fail "dpkg does not list shepherd as installed"
bin=$root/usr/bin
for p in shepherd shepherd-master shepherd-worker; do [[ -x "$bin/$p" ]] || fail "no $p in /usr/bin"; done
[[ -f $root/usr/share/shepherd/configs/jobs/quick.txtpb ]] || fail "no shipped job files"

# 3. Every directly linked library resolves and comes from a declared package. One dpkg -S and
# one dpkg-query for all of them (each call reads the whole database).
declare -A lib_path=() lib_owner=()
for p in shepherd shepherd-master shepherd-worker; do
  ldd "$bin/$p" > "$tmp/ldd" 2>&1 || fail "ldd $p"
  if grep -q "not found" "$tmp/ldd"; then cat "$tmp/ldd"; fail "$p: a library is missing"; fi
  for soname in $(readelf -d "$bin/$p" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    path=$(awk -v s="$soname" '$1 == s { print $3 }' "$tmp/ldd")
    [[ -n "$path" ]] || fail "$p: $soname not resolved"
    lib_path[$soname]=$path
  done
done
owners() { dpkg -S "$@" 2>/dev/null | sed -n 's/^\([^:,]*\)\(:[^:]*\)\?: \(.*\)$/\1 \3/p' || true; }
while read -r pkg path; do
  for soname in "${!lib_path[@]}"; do [[ "${lib_path[$soname]}" == "$path" ]] && lib_owner[$soname]=$pkg; done
done < <(owners "${lib_path[@]}")
for soname in "${!lib_path[@]}"; do  # a path dpkg knows only as its target (merged /usr, links)
  [[ -n "${lib_owner[$soname]:-}" ]] && continue
  real=$(readlink -f "${lib_path[$soname]}")
  lib_owner[$soname]=$(owners "$real" "${real/#\/usr\/lib\//\/lib\/}" | head -n 1 | cut -d' ' -f1)
  [[ -n "${lib_owner[$soname]}" ]] || fail "$soname (${lib_path[$soname]}) belongs to no package"
done
# A package may be named by a virtual package it provides (libspdlog1.10 provides the
# libspdlog1.10-fmt9 its shlibs file names).
declare -A names_of=()
while read -r pkg provides; do
  names_of[$pkg]="$pkg $(sed 's/([^)]*)//g; s/ //g; s/,/ /g' <<< "$provides")"
done < <(dpkg-query -W -f='${Package} ${Provides}\n' $(printf '%s\n' "${lib_owner[@]}" | sort -u))
for soname in "${!lib_owner[@]}"; do
  pkg=${lib_owner[$soname]}
  ok=0
  for name in ${names_of[$pkg]:-$pkg}; do grep -qxF "$name" <<< "$declared" && ok=1; done
  [[ $ok -eq 1 ]] || fail "$soname is in $pkg, which Depends does not name"
done
echo "package_test: ${#lib_path[@]} libraries linked directly, all from declared packages"

# 4. The installed programs run.
"$bin/shepherd" --help > "$tmp/help" || fail "shepherd --help"
grep -q simulate "$tmp/help" || fail "shepherd --help lists no simulate"
"$bin/shepherd-master" --help | grep -q -- --state-dir || fail "shepherd-master --help"
"$bin/shepherd-worker" --help | grep -q -- --master || fail "shepherd-worker --help"
"$bin/shepherd" simulate --scenario herding-c2 --seed 1 --json > "$tmp/sim.json" || fail "simulate"
"$build/cli/shepherd" simulate --scenario herding-c2 --seed 1 --json > "$tmp/sim-build.json"
cmp -s "$tmp/sim.json" "$tmp/sim-build.json" || fail "the installed simulate differs from the build tree's"
echo "package_test: simulate herding-c2 seed 1: $(cat "$tmp/sim.json")"

# 5. A tiny job through the installed master and worker.
port=$(( 20000 + RANDOM % 20000 ))
addr="tcp://127.0.0.1:$port"
"$bin/shepherd-master" --listen "$addr" --status "tcp://127.0.0.1:$((port + 1))" \
  --state-dir "$tmp/state" --log-level warn > "$tmp/master.log" 2>&1 &
pids+=($!)
"$bin/shepherd-worker" --master "$addr" --threads 2 > "$tmp/worker.log" 2>&1 &
pids+=($!)
sed -e 's/^budget: .*/budget: 40/' -e 's/population: 100 elites: 20 seeds_per_generation: 10/population: 10 elites: 2 seeds_per_generation: 2/' \
  "$root/usr/share/shepherd/configs/jobs/evocmy-quick.txtpb" > "$tmp/tiny.txtpb"
job=""
for _ in $(seq 1 50); do
  job=$("$bin/shepherd" submit "$tmp/tiny.txtpb" --master "$addr" --json 2>/dev/null | grep -o '[0-9]\+' | head -n 1) && break
  sleep 0.2
done
[[ -n "$job" ]] || { cat "$tmp/master.log"; fail "submit to the installed master"; }
timeout 120 "$bin/shepherd" watch "$job" --master "$addr" > "$tmp/watch.log" 2>&1 ||
  { cat "$tmp/watch.log" "$tmp/master.log" "$tmp/worker.log"; fail "the tiny job did not finish"; }
"$bin/shepherd" result "$job" --master "$addr" > "$tmp/result.txt" 2>&1 || { cat "$tmp/result.txt"; fail "result"; }
echo "package_test: tiny job $job finished; $(head -n 1 "$tmp/result.txt")"
echo "package_test: PASS"
