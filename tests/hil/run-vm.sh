#!/usr/bin/env bash
# Emulated-hardware suite: boots Debian's own kernel in qemu-system-x86_64 (TCG) with the kernel's
# test drivers (vivid for V4L2, gpio-sim for GPIO) and runs bodynav_hil and `bodynav run` inside.
#
#   tests/hil/run-vm.sh WORK BODYNAV_HIL BODYNAV
#   tests/hil/run-vm.sh WORK --cache-only
#
# The kernel, its modules and headers and the kernel source come from Debian packages (apt-get
# download, unpacked, never installed) into a cache built once: $BODYNAV_CACHE, else .cache/hil in
# the source tree. gpio-sim is not built in Debian's kernel, so it is built there out of tree.
# Results: WORK/results/<test>.rc and .log, read by tests/hil/result.sh; each boot's console in
# WORK/console.N.txt, all of them in WORK/console.txt. Exits 77 (skipped) when a tool the suite needs
# is missing.
set -euo pipefail
work="$1" hil_bin="$2" bodynav_bin="${3:-}"
src="$(cd "$(dirname "$0")/../.." && pwd)"
cache="${BODYNAV_CACHE:-$src/.cache/hil}"
rm -rf "$work"
mkdir -p "$work/results"

skip() {
  echo "hil: skipped: $*"
  echo "$*" > "$work/skipped"
  exit 77
}
for tool in qemu-system-x86_64 flock depmod cpio apt-get dpkg-deb make gcc xz ldd; do
  command -v "$tool" >/dev/null || skip "$tool is missing (run scripts/setup.sh)"
done
[ -x /bin/busybox ] || skip "/bin/busybox is missing (busybox-static; run scripts/setup.sh)"
[ -f /usr/share/busybox/busybox.links ] || true

# ---------------------------------------------------------------------------------------- cache
build_cache() {
  local t0=$SECONDS
  # The kernel the metapackage points at now; headers, kbuild and source of the same version are
  # downloaded together, so they always match the image.
  local kver
  kver="$(apt-cache depends linux-image-amd64 | sed -n 's/^ *Depends: linux-image-\(.*-amd64\)$/\1/p' | sed -n 1p)"
  [ -n "$kver" ] || { echo "hil: cannot tell the current kernel (apt-cache depends linux-image-amd64; run apt-get update)"; exit 1; }
  echo "hil: building the cache in $cache for kernel $kver"
  rm -rf "$cache.tmp"
  mkdir -p "$cache.tmp/debs" "$cache.tmp/root"
  (cd "$cache.tmp/debs" && apt-get download -q "linux-image-$kver" "linux-headers-$kver" \
      "linux-headers-${kver%-amd64}-common" linux-kbuild-6.1 linux-source-6.1 udev 2>&1 | grep -v '^W: Download is performed unsandboxed' || true)
  for p in "linux-image-$kver" "linux-headers-$kver" "linux-headers-${kver%-amd64}-common" linux-kbuild-6.1 linux-source-6.1 udev; do
    ls "$cache.tmp/debs/${p}_"*.deb >/dev/null 2>&1 || { echo "hil: could not download $p"; exit 1; }
  done
  local ver_img ver_kb
  ver_img="$(dpkg-deb -f "$cache.tmp/debs/linux-image-${kver}_"*.deb Version)"
  ver_kb="$(dpkg-deb -f "$cache.tmp/debs/linux-kbuild-6.1_"*.deb Version)"
  [ "$ver_img" = "$ver_kb" ] || { echo "hil: linux-image $ver_img and linux-kbuild $ver_kb differ"; exit 1; }
  local root="$cache.tmp/root"
  for d in "$cache.tmp/debs/linux-image-"*.deb "$cache.tmp/debs/linux-headers-"*.deb "$cache.tmp/debs/linux-kbuild-"*.deb; do
    dpkg-deb -x "$d" "$root"
  done
  # The headers' Makefile includes the common headers by absolute path: point it into the cache.
  sed -i "s#^include /usr/src/#include $root/usr/src/#" "$root/usr/src/linux-headers-$kver/Makefile"
  local ks="$cache.tmp/linux-source"
  mkdir -p "$ks"
  dpkg-deb --fsys-tarfile "$cache.tmp/debs/linux-source-6.1_"*.deb |
    tar -xO ./usr/src/linux-source-6.1.tar.xz |
    tar -xJ -C "$ks" --strip-components=1 linux-source-6.1/drivers/gpio/gpio-sim.c \
      linux-source-6.1/drivers/gpio/gpiolib.h linux-source-6.1/kernel/irq/irq_sim.c \
      linux-source-6.1/drivers/media/test-drivers/vimc
  # gpio-sim with the interrupt simulator compiled in (CONFIG_IRQ_SIM is off in Debian's kernel);
  # irq_to_desc() is not exported, generic_handle_irq() does the same for a simple irq.
  local m="$cache.tmp/gpio-sim"
  mkdir -p "$m"
  cp "$ks/drivers/gpio/gpio-sim.c" "$m/gpio-sim-main.c"
  cp "$ks/drivers/gpio/gpiolib.h" "$ks/kernel/irq/irq_sim.c" "$m/"
  sed -i 's/handle_simple_irq(irq_to_desc(irqnum))/generic_handle_irq(irqnum)/' "$m/irq_sim.c"
  grep -q 'generic_handle_irq(irqnum)' "$m/irq_sim.c" || { echo "hil: irq_sim.c patch did not apply"; exit 1; }
  printf 'obj-m += gpio-sim.o\ngpio-sim-y := gpio-sim-main.o irq_sim.o\n' > "$m/Kbuild"
  make -s -C "$root/usr/src/linux-headers-$kver" M="$m" modules 2>&1 | grep -v 'Skipping BTF' || true
  [ -f "$m/gpio-sim.ko" ] || { echo "hil: gpio-sim.ko did not build"; exit 1; }
  # vimc (the media-controller test driver libcamera has a pipeline for): as shipped, built as a module.
  local v="$cache.tmp/vimc"
  cp -r "$ks/drivers/media/test-drivers/vimc" "$v"
  sed -i 's/obj-$(CONFIG_VIDEO_VIMC)/obj-m/' "$v/Makefile"
  make -s -C "$root/usr/src/linux-headers-$kver" M="$v" modules 2>&1 | grep -v 'Skipping BTF' || true
  [ -f "$v/vimc.ko" ] || { echo "hil: vimc.ko did not build"; exit 1; }
  mkdir -p "$root/lib/modules/$kver/extra"
  cp "$m/gpio-sim.ko" "$v/vimc.ko" "$root/lib/modules/$kver/extra/"
  # udevd and udevadm for libcamera inside the VM (unpacked, not installed on this machine).
  dpkg-deb -x "$cache.tmp/debs/udev_"*.deb "$cache.tmp/udev"
  depmod -b "$root" "$kver"
  rm -rf "$cache.tmp/debs/linux-source-6.1_"*.deb "$ks"  # 140 MB no longer needed
  echo "$kver" > "$cache.tmp/kver"
  echo "$cache_format" > "$cache.tmp/format"
  rm -rf "$cache"
  mv "$cache.tmp" "$cache"
  sed -i "s#$cache.tmp/#$cache/#" "$cache/root/usr/src/linux-headers-$kver/Makefile"
  echo "hil: cache built in $((SECONDS - t0)) s"
}
# One cache builder at a time (two build trees may share $BODYNAV_CACHE).
mkdir -p "$(dirname "$cache")"
exec 9>"$cache.lock"
flock 9
cache_format=2  # raise when build_cache changes what it makes
[ -f "$cache/kver" ] && [ "$(cat "$cache/format" 2>/dev/null)" = "$cache_format" ] || build_cache
flock -u 9
[ "$hil_bin" = "--cache-only" ] && exit 0
kver="$(cat "$cache/kver")"
kroot="$cache/root"

# ------------------------------------------------------------------------------------ initramfs
t0=$SECONDS
ir="$work/initramfs"
mkdir -p "$ir"/{bin,sbin,dev,proc,sys,tmp,hil,etc,lib/modules/"$kver"}
cp /bin/busybox "$ir/bin/busybox"
for applet in $("$ir/bin/busybox" --list); do
  [ -e "$ir/bin/$applet" ] || ln -s busybox "$ir/bin/$applet"
done
cp "$hil_bin" "$ir/hil/bodynav_hil"
cp "$bodynav_bin" "$ir/hil/bodynav"
cp "$src/config/default.yaml" "$ir/hil/default.yaml"
# Each binary's shared libraries, at the paths the loader looks for them.
for lib in $(ldd "$hil_bin" "$bodynav_bin" | awk '/=> \//{print $3} /^\t\/lib/{print $1}' | sort -u); do
  mkdir -p "$ir$(dirname "$lib")"
  cp -L "$lib" "$ir$lib"
done
# The modules the tests need, with everything they depend on (from modules.dep).
moddep="$kroot/lib/modules/$kver/modules.dep"
declare -A want=()
add_mod() {
  local path
  path="$(awk -F: -v m="/$1.ko" 'index($1, m) && substr($1, length($1) - length(m) + 1) == m {print $0; exit}' "$moddep")"
  [ -n "$path" ] || { echo "hil: module $1 not in $moddep"; exit 1; }
  local f
  for f in ${path//:/ }; do want["$f"]=1; done
}
for mod in configfs vivid gpio-sim vimc; do add_mod "$mod"; done
for f in "${!want[@]}"; do
  mkdir -p "$ir/lib/modules/$kver/$(dirname "$f")"
  cp "$kroot/lib/modules/$kver/$f" "$ir/lib/modules/$kver/$f"
done
cp "$kroot/lib/modules/$kver"/modules.{order,builtin,builtin.modinfo} "$ir/lib/modules/$kver/" 2>/dev/null || true
depmod -b "$ir" "$kver"
# udevd and its rules, with v4l_id for 60-persistent-v4l.rules: the /dev/v4l/by-path links, and
# libcamera lists only devices that udev has processed.
mkdir -p "$ir/lib/systemd" "$ir/lib/udev" "$ir/run" "$ir/etc/udev"
udev="$cache/udev"
cp "$udev/bin/udevadm" "$ir/bin/udevadm"
ln -sf /bin/udevadm "$ir/lib/systemd/systemd-udevd"
cp -r "$udev/lib/udev/rules.d" "$ir/lib/udev/"
cp "$udev/lib/udev/v4l_id" "$ir/lib/udev/"
copy_libs() {
  local lib
  for lib in $(ldd "$@" | awk '/=> \//{print $3} /^\t\/lib/{print $1}' | sort -u); do
    [ -e "$ir$lib" ] && continue
    mkdir -p "$ir$(dirname "$lib")"
    cp -L "$lib" "$ir$lib"
  done
}
copy_libs "$udev/bin/udevadm" "$udev/lib/udev/v4l_id"
# libcamera (when the test binary links it): its vimc IPA module and data.
lcdir=/usr/lib/x86_64-linux-gnu/libcamera
hil_libs="$(ldd "$hil_bin")"
if [[ "$hil_libs" == *libcamera* ]] && [ -f "$lcdir/ipa_vimc.so" ]; then
  mkdir -p "$ir$lcdir" "$ir/usr/share/libcamera/ipa"
  cp "$lcdir"/ipa_vimc.so "$lcdir"/ipa_vimc.so.sign "$lcdir"/vimc_ipa_proxy "$ir$lcdir/"
  cp -r /usr/share/libcamera/ipa/vimc "$ir/usr/share/libcamera/ipa/"
  copy_libs "$lcdir/ipa_vimc.so" "$lcdir/vimc_ipa_proxy"
  touch "$ir/hil/with-libcamera"
fi
cp "$src/tests/hil/vm-init.sh" "$ir/init"
chmod +x "$ir/init"
(cd "$ir" && find . | cpio -o -H newc --quiet) > "$work/initramfs.cpio"
echo "hil: initramfs $(du -m "$work/initramfs.cpio" | cut -f1) MB (${#want[@]} modules) in $((SECONDS - t0)) s"

# ------------------------------------------------------------------------------------------ boot
# The emulated kernel can lock up (CI once saw a soft lockup on one vCPU, with the other's timers
# stopped, 600 s into belt-stuck; the same test passes in well under a second on every other
# run). softlockup_panic turns such a lock-up into a panic, which ends the VM at once
# (-no-reboot), and loglevel=5 puts the lock-up's stack trace on the console. The suite then boots
# again and runs only the tests without a result: the test the VM stopped in is rerun once, and its
# log says so; a test that stops the VM twice fails.
# BODYNAV_HIL_CRASH=TEST crashes the kernel (sysrq c) when TEST starts on the first boot: it
# exercises this path.
max_boots=3
stopped_once=" "
skip=""
: > "$work/console.txt"
boot=1
while :; do
  t0=$SECONDS
  extra=""
  [ $boot -eq 1 ] && [ -n "${BODYNAV_HIL_CRASH:-}" ] && extra=" hil.crash=$BODYNAV_HIL_CRASH"
  set +e
  timeout 450 qemu-system-x86_64 -accel tcg -cpu max -smp 2 -m 2048 -nographic -no-reboot \
    -kernel "$kroot/boot/vmlinuz-$kver" -initrd "$work/initramfs.cpio" \
    -append "console=ttyS0 quiet loglevel=5 panic=-1 softlockup_panic=1 hil.skip=${skip:-none}$extra" \
    </dev/null > "$work/console.$boot.log" 2>&1
  qrc=$?
  set -e
  echo "hil: boot $boot: VM ran $((SECONDS - t0)) s (qemu exit $qrc)"
  tr -d '\r' < "$work/console.$boot.log" > "$work/console.$boot.txt"
  cat "$work/console.$boot.txt" >> "$work/console.txt"
  awk -v dir="$work/results" '
    /^HIL-BEGIN / { name = $2; lf = dir "/" name ".log"; printf "" > lf; next }
    /^HIL-RESULT / { print $3 > (dir "/" $2 ".rc"); close(dir "/" $2 ".rc"); close(lf); name = ""; next }
    name != "" { print > lf }
  ' "$work/console.$boot.txt"
  grep -E '^HIL-(RESULT|BOOT)' "$work/console.$boot.txt" || true
  grep -q '^HIL-DONE' "$work/console.$boot.txt" && break
  stopped_in="$(awk '/^HIL-BEGIN /{n=$2} /^HIL-RESULT /{n=""} END{print n}' "$work/console.$boot.txt")"
  echo "hil: boot $boot did not finish its tests; it stopped in '${stopped_in:-(before the first test)}'; console tail:"
  tail -n 60 "$work/console.$boot.txt"
  if [ -n "$stopped_in" ]; then
    mv "$work/results/$stopped_in.log" "$work/results/$stopped_in.boot$boot.log" 2>/dev/null || true
    if [[ "$stopped_once" == *" $stopped_in "* ]]; then
      # A second stop in the same test: it fails, with both boots' output.
      { echo "the emulated machine stopped in this test on two boots; output of each:"
        cat "$work/results/$stopped_in".boot*.log; } > "$work/results/$stopped_in.log"
      echo 124 > "$work/results/$stopped_in.rc"
    fi
    stopped_once="$stopped_once$stopped_in "
  fi
  boot=$((boot + 1))
  if [ $boot -gt $max_boots ]; then
    echo "hil: the VM stopped $max_boots times; giving up"
    exit 1
  fi
  skip="$(cd "$work/results" && ls -- *.rc 2>/dev/null | sed 's/\.rc$//' | paste -sd, -)"
  echo "hil: boot $boot runs the tests without a result (done: ${skip:-none})"
done
# A test rerun after the machine stopped in it says so at the top of its log.
for f in "$work/results"/*.boot*.log; do
  [ -e "$f" ] || continue
  name="$(basename "$f")"; name="${name%%.boot*}"
  b="${f##*.boot}"; b="${b%.log}"
  [ -f "$work/results/$name.rc" ] && [ "$(cat "$work/results/$name.rc")" != 124 ] || continue
  { echo "note: the emulated machine stopped (kernel lock-up or crash) while this test ran on boot $b;"
    echo "this result is from a fresh boot. Output of boot $b:"
    sed 's/^/  | /' "$f"
    echo "Output of the rerun:"
    cat "$work/results/$name.log"; } > "$work/results/$name.log.new"
  mv "$work/results/$name.log.new" "$work/results/$name.log"
  echo "hil: $name was rerun on a fresh boot after the machine stopped in it on boot $b"
done
n=$(ls "$work/results"/*.rc 2>/dev/null | wc -l)
echo "hil: $n results in $boot boot(s)"
