# A full disk: a 2 MiB tmpfs filled to 4 KiB free. Every writer fails with exit 2 naming the file and the
# reason, and the good files written before (curve, table, verify report, a reference) are untouched.
source "$(dirname "$0")/lib.sh"
if [[ $(id -u) -ne 0 ]]; then
  echo "skipped: mounting a size-limited tmpfs needs root"
  exit 77
fi
mkdir -p mnt
if ! mount -t tmpfs -o size=2m tmpfs mnt 2>/dev/null; then
  echo "skipped: cannot mount a tmpfs here (no CAP_SYS_ADMIN)"
  exit 77
fi
trap 'umount mnt' EXIT
out=mnt/out
mkdir -p $out mnt/root
cp -r "$SRC/../verification/roots/reported/." mnt/root/
"$W" run "$SCENES/lattice-sc.toml" --out $out --quiet >/dev/null || fail "good run"
"$W" bridge-table --out $out/t.h5 --ratio-max 2 --ratio-nodes 4 --suction-nodes 4 --gap-nodes 4 >/dev/null ||
  fail "good table"
"$W" verify --root mnt/root --out $out/verify >/dev/null || fail "good verify"
"$W" bridge-accuracy --out $out/e.csv --laws toroidal >/dev/null || fail "good bridge-accuracy"
# verify clears a case's folder before it reruns it (by design); its reports must survive.
keep() { sums $out | grep -v -e '/verify/c/' -e '/verify/.locks/' -e 'wetdem-verify.lock'; sums mnt/root; }
before=$(keep)
avail=$(df -B1 --output=avail mnt | tail -1)
dd if=/dev/zero of=mnt/fill bs=4096 count=$(((avail - 4096) / 4096)) 2>/dev/null

disk_full='No space left|disk full'
expect 2 "$disk_full" -- "$W" run "$SCENES/lattice-sc.toml" --out $out --quiet
expect 2 "$disk_full" -- "$W" bridge-table --out $out/t.h5 --ratio-max 2 --ratio-nodes 4 --suction-nodes 4 --gap-nodes 4
expect 2 "$disk_full" -- "$W" bridge-accuracy --out $out/e.csv --laws toroidal
expect 2 "$disk_full" -- "$W" reference closed-form --packing cubic --diameter 2e-4 --suction-min 100 \
  --suction-max 1e5 --points 2000 --out $out/c.csv
expect 2 "$disk_full" -- "$W" bridge-yade-tables --dir $out --law toroidal --distances 10 --pressures 40
dd if=/dev/zero of=mnt/fill2 bs=1024 2>/dev/null # now not a byte free
expect 2 "$disk_full" -- "$W" verify --root mnt/root --out $out/verify
expect 2 "$disk_full" -- "$W" reference update --root mnt/root --case c --out "$WORK/update"
if [[ "$before" == "$(keep)" ]]; then pass "earlier good files unchanged"; else
  fail "earlier good files changed"
  diff <(echo "$before") <(keep)
fi
no_temporaries mnt "full disk"
finish
