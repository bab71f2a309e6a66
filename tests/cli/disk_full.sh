#!/usr/bin/env bash
# Output on a full disk and after a kill (io/run_output.hpp): every output file is written to
# a temporary name and renamed, or appended and cut back to its last whole row, so
#  1 a run whose disk fills (a 300 KiB tmpfs when we may mount one, and a 250 KiB file size
#    limit, ulimit -f) stops with exit 4 and "ERROR TERMINATION: output: cannot write '...':
#    <reason> (disk full ...", and everything it wrote before is readable: result.pvd parses
#    and names only complete files, glstat.csv holds whole rows only, no .tmp is left;
#  2 a run killed (SIGKILL) mid-run leaves the same.
set -u
export OMP_WAIT_POLICY=PASSIVE  # one thread each; no spinning on the shared CI cores
bin=$1; src=$2
tmp=$(mktemp -d)
mounted=0
cleanup() { [ $mounted -eq 1 ] && umount "$tmp/disk"; rm -rf "$tmp"; }
trap cleanup EXIT
fail=0
readable() {  # DIR [kill]: every earlier file complete (after a kill a .tmp may remain)
  /usr/bin/python3 - "$1" "${2:-}" "$src/tests/data/read_vtk.py" <<'PY' || return 1
import glob, os, subprocess, sys, xml.etree.ElementTree as ET
d = sys.argv[1]
sets = list(ET.parse(os.path.join(d, "result.pvd")).getroot().iter("DataSet"))
assert sets, "no field output listed"
for x in sets:  # raw appended data: a complete file ends with the closing tag
    data = open(os.path.join(d, x.get("file")), "rb").read()
    assert data.endswith(b"</VTKFile>\n"), x.get("file")
last = os.path.join(d, sets[-1].get("file"))  # and VTK's own reader opens the newest one
subprocess.run(["/usr/bin/python3", sys.argv[3], "vtk", last], check=True, stdout=subprocess.DEVNULL)
rows = open(os.path.join(d, "glstat.csv")).read().split("\n")
assert rows[-1] == "", "glstat.csv does not end with a whole row"
widths = {len(r.split(",")) for r in rows[1:-1]}
assert widths == {15}, widths
tmps = glob.glob(os.path.join(d, "*.tmp"))
assert not tmps or sys.argv[2] == "kill", tmps
print(f"ok   {len(sets)} field files readable, {len(rows) - 3} whole glstat rows, no .tmp left")
PY
}
sed -e 's/^end_time = .*/end_time = 1.0e-4/' -e 's/^output_interval = .*/output_interval = 2.0e-6/' \
    -e 's/^history_interval = .*/history_interval = 1.0e-7/' \
  "$src/examples/elastic-bar.toml" > "$tmp/bar.toml"

# 1 full disk: a 300 KiB tmpfs (fills at the second .vtp: the atomic rename path), when we may
#   mount one; and always a 250 KiB file size limit (a .vtp is 187 KiB; glstat.csv, 290 bytes a row, passes it
#   mid-run: the appended-row path; SIGXFSZ ignored so the write fails with EFBIG instead).
full_disk() {  # NAME: runs bar.toml into $tmp/NAME/out under the limit set up by the caller
  rc=$1; out=$2
  [ $rc -eq 4 ] || { echo "FAIL: $how: exit code $rc, expected 4"; cat "$tmp/stderr"; fail=1; }
  msg=$(grep "ERROR TERMINATION: output: cannot write" "$tmp/stdout")
  case "$msg" in
    *"(disk full or file size limit reached; the files written before this one are complete)"*) echo "ok   $how: $msg" ;;
    *) echo "FAIL: $how: message '$msg'"; tail -3 "$tmp/stdout"; fail=1 ;;
  esac
  readable "$out" || fail=1
}
mkdir -p "$tmp/disk"
if mount -t tmpfs -o size=300k tmpfs "$tmp/disk" 2>/dev/null; then
  mounted=1; how="300 KiB tmpfs"
  "$bin" run "$tmp/bar.toml" --out "$tmp/disk/out" --quiet --threads 1 > "$tmp/stdout" 2> "$tmp/stderr"
  full_disk $? "$tmp/disk/out"
else
  echo "skip 300 KiB tmpfs: mount not permitted here"
fi
how="ulimit -f 250"
( trap '' XFSZ; ulimit -f 250; exec "$bin" run "$tmp/bar.toml" --out "$tmp/limited" --quiet --threads 1 ) > "$tmp/stdout" 2> "$tmp/stderr"
full_disk $? "$tmp/limited"

# 2 killed
"$bin" run "$tmp/bar.toml" --out "$tmp/killed" --quiet --threads 1 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do
  [ "$(ls "$tmp/killed" 2>/dev/null | grep -c vtp)" -ge 3 ] && break
  sleep 0.05
done
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
readable "$tmp/killed" kill || fail=1
[ $fail -eq 0 ] && echo "passed" || echo "failed"
exit $fail
