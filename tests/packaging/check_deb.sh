#!/usr/bin/env bash
# check_deb.sh BUILD_DIR ARCH: builds the .deb of BUILD_DIR (CPack), lists it (dpkg -c), unpacks it
# into a scratch root (dpkg -x) and checks what a real install needs is there and right:
#   - the control fields (Package, Architecture = ARCH, Depends covering every library the
#     executable links, conffiles),
#   - /usr/bin/bodynav built for ARCH (file and readelf),
#   - the unit, which passes the unit checks (verify, exposure) against the unpacked executable,
#   - /etc/bodynav/board.yaml, the shipped tuning and worlds,
#   - the sysusers and tmpfiles snippets, applied to the scratch root, make the bodynav user in
#     groups video/gpio/audio and the map folder it owns.
set -euo pipefail
build="$(cd "$1" && pwd)" arch="$2"
here="$(cd "$(dirname "$0")" && pwd)"
case "$arch" in
  amd64) machine="Advanced Micro Devices X86-64" filetype="x86-64" ;;
  arm64) machine="AArch64" filetype="ARM aarch64" ;;
  armhf) machine="ARM" filetype="ARM, EABI5" ;;
  *) echo "unknown arch $arch"; exit 2 ;;
esac
for tool in dpkg-deb file readelf; do
  command -v $tool >/dev/null || { echo "$tool not installed: skipped"; exit 77; }
done
problems=()
problem() { problems+=("$*"); echo "PROBLEM: $*"; }

out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
t0=$SECONDS
(cd "$build" && cpack -G DEB -B "$out/cpack" >"$out/cpack.log" 2>&1) || { cat "$out/cpack.log"; exit 1; }
deb=$(ls "$out"/cpack/bodynav_*.deb)
echo "built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB) in $((SECONDS - t0)) s"
echo "--- dpkg -c"
dpkg -c "$deb" | awk '{print $1, $2, $6, $7, $8}'
echo "--- control"
dpkg-deb -f "$deb" Package Version Architecture Depends Recommends
[ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] || problem "Architecture is not $arch"
control_files=$(dpkg-deb --ctrl-tarfile "$deb" | tar -t)
for s in conffiles postinst prerm postrm; do
  grep -qx "./$s" <<<"$control_files" || problem "no $s in the control archive"
done
grep -qx /etc/bodynav/board.yaml <<<"$(dpkg-deb -I "$deb" conffiles)" || problem "board.yaml is not a conffile"

root="$out/root"
dpkg -x "$deb" "$root"
for f in usr/bin/bodynav usr/lib/systemd/system/bodynav.service etc/bodynav/board.yaml \
         usr/lib/sysusers.d/bodynav.conf usr/lib/tmpfiles.d/bodynav.conf \
         usr/lib/udev/rules.d/60-bodynav.rules usr/share/bodynav/config/default.yaml \
         usr/share/bodynav/board/sim.yaml usr/share/bodynav/worlds/home.yaml; do
  [ -e "$root/$f" ] || problem "/$f missing"
done
bin="$root/usr/bin/bodynav"
echo "--- file: $(file -b "$bin")"
file -b "$bin" | grep -q "$filetype" || problem "/usr/bin/bodynav is not a $filetype executable"
readelf -h "$bin" | grep -q "Machine: *$machine" || problem "readelf: machine is not $machine"
[ -x "$bin" ] || problem "/usr/bin/bodynav is not executable"
file -b "$bin" | grep -q ", stripped" || problem "/usr/bin/bodynav is not stripped"

# Every NEEDED library must come from a package that Depends names. The package that owns a
# soname has the same name on every Debian architecture, so the host's native copy tells which.
depends=" $(dpkg-deb -f "$deb" Depends | sed -E 's/ *\([^)]*\)//g; s/,/ /g') "
multiarch=$(gcc -print-multiarch)
for soname in $(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
  owner=$(dpkg -S "*/$multiarch/$soname" 2>/dev/null | head -1 | cut -d: -f1 || true)
  if [ -z "$owner" ]; then problem "no package owns $soname on this host"; continue; fi
  [[ "$depends" == *" $owner "* ]] || problem "$soname comes from $owner, which Depends lacks"
done
echo "NEEDED libraries checked against Depends: $(readelf -d "$bin" | grep -c NEEDED)"

echo "--- unit (against the unpacked executable)"
"$here/../systemd/check_unit.sh" "$root/usr/lib/systemd/system/bodynav.service" "$bin" 2.5 \
  | grep -v '^✗' || problem "the installed unit fails its checks"

if command -v systemd-sysusers >/dev/null && command -v systemd-tmpfiles >/dev/null; then
  echo "--- sysusers + tmpfiles in the scratch root"
  printf 'root:x:0:0::/root:/bin/sh\n' >"$root/etc/passwd"
  printf 'root:x:0:\nvideo:x:44:\naudio:x:29:\n' >"$root/etc/group"
  systemd-sysusers --root="$root" >/dev/null 2>&1 || problem "systemd-sysusers failed"
  systemd-tmpfiles --root="$root" --create >/dev/null 2>&1 || problem "systemd-tmpfiles failed"
  uid=$(awk -F: '$1 == "bodynav" {print $3}' "$root/etc/passwd")
  [ -n "$uid" ] || problem "no bodynav user"
  for g in video gpio audio; do
    grep -Eq "^$g:x:[0-9]+:(.*,)?bodynav(,|$)" "$root/etc/group" || problem "bodynav not in group $g"
  done
  [ "$(stat -c '%u %a' "$root/var/lib/bodynav" 2>/dev/null)" = "$uid 750" ] ||
    problem "/var/lib/bodynav is not owned by bodynav with mode 0750"
  grep bodynav "$root/etc/passwd" "$root/etc/group"
fi

if [ ${#problems[@]} -gt 0 ]; then
  printf 'FAILED: %s\n' "${problems[@]}"
  exit 1
fi
echo "deb ok: $(basename "$deb")"
