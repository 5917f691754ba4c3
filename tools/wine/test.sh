#!/usr/bin/env bash
# The win64 binary of dist/RailWear.fmu under wine, against the linux64 one: tools/wine/driver.c,
# built with MinGW-w64 for win64 and with gcc for linux64, loads each library from the unpacked
# FMU, instantiates RailWear with a file:///Z:/... URI (wine's drive Z: is /) to the unpacked
# resources and checks that they were found, makes the bad calls, runs the quick case for 2 s,
# serializes and restores the state, and prints the outputs; compare.py checks that the statuses
# are the same and the outputs agree within 1e-9 relative, and prints the largest difference.
# Installs wine64 (Debian's wine 8.0, --no-install-recommends, 23 packages, about 105 MB to
# download) when it is missing and this runs as root. wine 8.0 lacks bcryptprimitives.dll's
# ProcessPrng (Windows 10+), so a stand-in (bcryptprimitives.c) is built beside the driver.
# Usage: bash tools/wine/test.sh [FMU]   (default dist/RailWear.fmu, built with win64)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
HERE="$ROOT/tools/wine"
FMU="$(realpath "${1:-$ROOT/dist/RailWear.fmu}")"
OUT="$ROOT/target/wine"
say() { echo "wine/test.sh: $*"; }
fail() { echo "wine/test.sh: error: $*" >&2; exit 1; }
t0=$(date +%s)
mkdir -p "$OUT"

WINE=""
for w in wine64 /usr/lib/wine/wine64; do
    if command -v "$w" >/dev/null; then WINE="$(command -v "$w")"; break; fi
done
if [ -z "$WINE" ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        say "installing wine64 (Debian's wine 8.0, no recommends, about 105 MB download)"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends wine64 \
            >"$OUT.apt.log" 2>&1 || { tail -20 "$OUT.apt.log" >&2; fail "apt-get install wine64 failed"; }
        WINE=/usr/lib/wine/wine64
        say "wine64 installed in $(( $(date +%s) - t0 )) s"
    else
        fail "wine64 is not installed and this is not root with apt-get: install wine64"
    fi
fi
command -v x86_64-w64-mingw32-gcc >/dev/null || fail "x86_64-w64-mingw32-gcc missing: run bash tools/cross/setup.sh"
[ -f "$FMU" ] || fail "$FMU not found: build it with cargo run -p fmubuild --release -- --platforms linux64,win64"

rm -rf "$OUT/fmu" && mkdir -p "$OUT/fmu" "$OUT/bin"
python3 - "$FMU" "$OUT/fmu" <<'PY'
import sys, zipfile
zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])
PY
for lib in binaries/linux64/RailWear.so binaries/win64/RailWear.dll; do
    [ -f "$OUT/fmu/$lib" ] || fail "$FMU has no $lib"
done
read -r GUID VRS < <(python3 - "$OUT/fmu/modelDescription.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
vrs = [v.get("valueReference") for v in root.iter("ScalarVariable")
       if v.get("causality") == "output" and v.find("Real") is not None]
print(root.get("guid"), ",".join(vrs))
PY
)
say "$(echo "$VRS" | tr ',' '\n' | wc -l) Real outputs to compare; GUID $GUID"

say "building the drivers (gcc for linux64, MinGW-w64 for win64) and the bcryptprimitives stand-in"
cc -O1 -Wall -o "$OUT/bin/driver" "$HERE/driver.c" -ldl -lm
x86_64-w64-mingw32-gcc -O1 -Wall -D__USE_MINGW_ANSI_STDIO=1 -o "$OUT/bin/driver.exe" "$HERE/driver.c"
x86_64-w64-mingw32-gcc -O1 -Wall -shared -o "$OUT/bin/bcryptprimitives.dll" "$HERE/bcryptprimitives.c" -ladvapi32

t1=$(date +%s)
say "linux64: driver on binaries/linux64/RailWear.so"
"$OUT/bin/driver" "$OUT/fmu/binaries/linux64/RailWear.so" "$GUID" "file://$OUT/fmu/resources" "$VRS" \
    >"$OUT/linux64.txt" || { cat "$OUT/linux64.txt" | grep -v '^out ' >&2; fail "the linux64 run failed"; }
grep -v '^out \|^status ' "$OUT/linux64.txt" | sed 's/^/  linux64: /'
t2=$(date +%s)

export WINEPREFIX="$OUT/prefix" WINEDEBUG=-all WINEARCH=win64
# No Mono or Gecko prompts; the stand-in beside the driver before any builtin bcryptprimitives.
export WINEDLLOVERRIDES="mscoree,mshtml=;bcryptprimitives=n,b"
if [ ! -d "$WINEPREFIX" ]; then
    say "creating the wine prefix $WINEPREFIX"
    "$WINE" wineboot --init >/dev/null 2>&1 || true
fi
t3=$(date +%s)
say "win64: driver.exe on binaries/win64/RailWear.dll under $("$WINE" --version)"
winpath() { echo "Z:$1" | tr '/' '\\'; }
"$WINE" "$OUT/bin/driver.exe" "$(winpath "$OUT/fmu/binaries/win64/RailWear.dll")" "$GUID" \
    "file:///Z:$OUT/fmu/resources" "$VRS" 2>"$OUT/win64.err" | tr -d '\r' >"$OUT/win64.txt" \
    || { grep -v '^out ' "$OUT/win64.txt" >&2; cat "$OUT/win64.err" >&2; fail "the win64 run under wine failed"; }
grep -v '^out \|^status ' "$OUT/win64.txt" | sed 's/^/  win64: /'
t4=$(date +%s)

python3 "$HERE/compare.py" "$OUT/linux64.txt" "$OUT/win64.txt" 1e-9
say "times: wine install/checks $(( t1 - t0 )) s, linux64 run $(( t2 - t1 )) s, wine prefix $(( t3 - t2 )) s, win64 run $(( t4 - t3 )) s"
say "passed"
