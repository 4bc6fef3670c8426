#!/usr/bin/env bash
# Installs a bitsim .deb on a clean Debian 12 and runs the default case there: a minimal
# bookworm made with debootstrap (from the mirror this machine's apt uses) in a scratch folder,
# `apt-get install ./bitsim_*.deb` inside it, then `bitsim simulate`. Run as root, after
# scripts/package-deb.sh:
#   scripts/check-deb.sh build/bitsim_0.1.0_amd64.deb
set -euo pipefail
deb="$(realpath "$1")"
root="$(mktemp -d /tmp/bitsim-clean-debian.XXXXXX)"
cleanup() {
  umount "$root/proc" 2>/dev/null || true
  rm -rf "$root"
}
trap cleanup EXIT
if ! command -v debootstrap >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap
fi
mirror="$(sed -n 's/^URIs: *\([^ ]*\).*/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -1)"
[ -n "$mirror" ] || mirror="$(awk '$1 == "deb" { print $2; exit }' /etc/apt/sources.list)"
echo "check-deb: debootstrap bookworm into $root" >&2
debootstrap --variant=minbase bookworm "$root" "$mirror" > "$root.debootstrap.log" 2>&1 ||
  { tail -20 "$root.debootstrap.log" >&2; exit 1; }
rm -f "$root.debootstrap.log"
mount -t proc proc "$root/proc"
cp "$deb" "$root/tmp/"
chroot "$root" apt-get update -qq
chroot "$root" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "./tmp/$(basename "$deb")" \
  > "$root/tmp/install.log" 2>&1 || { tail -30 "$root/tmp/install.log" >&2; exit 1; }
echo "check-deb: installed; its dependencies:" >&2
chroot "$root" dpkg-query -W -f='${Depends}\n' bitsim >&2
test -e "$root/usr/share/man/man1/bitsim.1" || { echo "check-deb: no man page installed" >&2; exit 1; }
chroot "$root" sh -c 'cd /tmp && bitsim simulate' >&2
echo "check-deb: bitsim simulate ran the default case on a clean Debian 12" >&2
# The Python module, with the packages the .deb recommends for it.
chroot "$root" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-numpy > "$root/tmp/python.log" 2>&1 ||
  { tail -30 "$root/tmp/python.log" >&2; exit 1; }
chroot "$root" sh -c 'cd /tmp && python3 -c "
import bitsim
r = bitsim.simulate(overrides=[\"voxel.size=0.5\", \"run.step_deg=2\"])
print(\"import bitsim:\", bitsim.__file__, r.summary[\"removed_volume_per_rev_mm3\"], \"mm3/rev\", len(r.steps[\"wob_N\"]), \"steps\")
"' >&2
