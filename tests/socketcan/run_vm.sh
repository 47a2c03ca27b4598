#!/usr/bin/env bash
# The CAN end-to-end test on real SocketCAN (vcan0) inside a QEMU-booted Debian kernel, for
# machines whose own kernel has no AF_CAN (DESIGN.md §3): the stock kernel package is
# downloaded with apt, its CAN modules and the tool with its shared libraries are packed into
# a busybox initramfs, and vm_test.sh runs inside. Exits 77 (ctest: skipped) only when the
# kernel package cannot be downloaded, saying why.
# TURNER makes the models here; VM_TOOL, the device commands of turner built for any x86-64,
# is /bin/turner in the VM.
#   run_vm.sh TURNER VM_TOOL TURNER_DEVICE CACHE_DIR
set -euo pipefail
turner="$1" vm_tool="$2" device="$3" cache="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mkdir -p "$cache"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in qemu-system-x86_64 cpio busybox dpkg-deb apt-get; do
  command -v "$tool" >/dev/null || fail "$tool not found: install qemu-system-x86 cpio busybox-static (./run does)"
done

# The kernel: the package linux-image-amd64 currently points to, downloaded once per build.
package=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: \(linux-image-[0-9].*\)$/\1/p' | head -1)
if [[ -z "$package" && $EUID -eq 0 ]]; then
  apt-get update -qq >/dev/null 2>&1 || true
  package=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: \(linux-image-[0-9].*\)$/\1/p' | head -1)
fi
if [[ -z "$package" ]]; then
  echo "SKIP: apt does not know linux-image-amd64 (no package lists: run apt-get update), so no kernel with AF_CAN to boot"
  exit 77
fi
deb=$(ls "$cache"/"${package}"_*.deb 2>/dev/null | head -1 || true)
if [[ -z "$deb" ]]; then
  if ! (cd "$cache" && apt-get download "$package" >"$work/apt.log" 2>&1); then
    echo "SKIP: cannot download $package with apt-get download: $(tail -1 "$work/apt.log")"
    exit 77
  fi
  deb=$(ls "$cache"/"${package}"_*.deb | head -1)
fi
kernel="$cache/kernel-$package"
if [[ ! -d "$kernel" ]]; then
  dpkg-deb -x "$deb" "$work/kernel"
  mv "$work/kernel" "$kernel"
fi
vmlinuz=$(ls "$kernel"/boot/vmlinuz-* | head -1)

root="$work/root"
mkdir -p "$root"/{bin,modules,data,proc,sys,dev,tmp}
for m in can-dev can can-raw can-isotp vcan; do
  ko=$(find "$kernel/lib/modules" -name "$m.ko" | head -1)
  [[ -n "$ko" ]] || fail "$m.ko not in $package"
  cp "$ko" "$root/modules/"
done
cp "$(command -v busybox)" "$root/bin/busybox"
# The tool and the device as built, with the shared libraries they load.
cp "$vm_tool" "$root/bin/turner"
cp "$device" "$root/bin/"
for program in "$vm_tool" "$device"; do
  for lib in $(ldd "$program" | grep -oE '/[^ ]+'); do
    mkdir -p "$root$(dirname "$lib")"
    cp -L "$lib" "$root$lib"
  done
done
cp "$here/vm_test.sh" "$root/vm_test.sh"
cat >"$root/init" <<'INIT'
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mount -t tmpfs tmp /tmp
for m in can-dev can can-raw can-isotp vcan; do insmod /modules/$m.ko || echo "insmod $m failed"; done
ip link add dev vcan0 type vcan && ip link set up vcan0
sh /vm_test.sh
echo "SOCKETCAN-RESULT: $?"
poweroff -f
INIT
chmod +x "$root/init"

# Two small models, made here where the trainer runs fast.
small=(--synthetic --completion-times 1 --layers 1 --batch 20 --feedback-warmup 1 --epochs 1)
for m in a:8 b:12; do
  "$turner" train "${small[@]}" --units "${m#*:}" --out "$work/${m%:*}" >/dev/null 2>&1
  "$turner" quantize "$work/${m%:*}/model-float.tmb" --synthetic --completion-times 1 --out "$root/data/${m%:*}.tmb" >/dev/null 2>&1
  "$turner" model info "$root/data/${m%:*}.tmb" | grep -oP 'CRC-32 \K[0-9a-f]{8}' >"$root/data/${m%:*}.crc"
done
cp "$root/data/a.tmb" "$root/data/damaged.tmb"
printf 'X' | dd of="$root/data/damaged.tmb" bs=1 seek=300 conv=notrunc status=none

(cd "$root" && find . | cpio -o -H newc --quiet) >"$work/initrd.cpio"
# -cpu max: the host programs are built for the host build's level (x86-64-v3 by default;
# AVX2 and FMA), which TCG's most capable CPU offers.
echo "booting $package ($(du -h "$work/initrd.cpio" | cut -f1) initramfs) under qemu-system-x86_64, no KVM"
timeout 240 qemu-system-x86_64 -cpu max -m 1024 -smp 2 -kernel "$vmlinuz" -initrd "$work/initrd.cpio" \
  -append "console=ttyS0 panic=-1 quiet" -nographic -no-reboot >"$work/console.log" 2>&1 || true
sed -n '/^vm: /,$p' "$work/console.log" | grep -v '^\[' | tr -d '\r'
result=$(grep -oE 'SOCKETCAN-RESULT: [0-9]+' "$work/console.log" | tail -1 | grep -oE '[0-9]+$' || true)
[[ -n "$result" ]] || { tail -30 "$work/console.log"; fail "the VM gave no result"; }
[[ "$result" == 0 ]] || fail "the CAN test inside the VM failed (status $result)"
