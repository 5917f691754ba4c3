#!/usr/bin/env bash
# Runs every test: the format and lint checks, cargo tests of the workspace (with the robustness
# tests in tests/), the FMU build for linux64 and win64 (with their symbol and library checks;
# tools/cross/setup.sh installs the win64 cross toolchain when it is missing), valgrind memcheck
# of the C API, the win64 DLL under wine against the linux64 library (tools/wine/test.sh, which
# installs wine64), and the fmpy / fmutool / libcosimpy / fmucontainer / ecospy suite in
# fmu_tests/. Exits
# non-zero on any failure.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
echo "== cargo fmt --all --check"
cargo fmt --all --check
# Lints every target. Clippy runs a check build of its own beside the test build: measured
# 18 Dec 2026 on the shared 2-core machine, 5.8 min wall (2.6 min CPU) from a clean target
# directory, 20-40 s when only the crate changed.
echo "== cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo test --workspace"
# Every random call sequence that reaches ExitInitializationMode builds the coupled model (the
# quick case, about 0.6 s a sequence), so CI runs 100 sequences; the full count is
# `RAILWEAR_FUZZ_SEQUENCES=10000 RAILWEAR_FUZZ_TIMEOUT=36000 cargo test --test fuzz_calls`.
export RAILWEAR_FUZZ_SEQUENCES="${RAILWEAR_FUZZ_SEQUENCES:-100}"
export RAILWEAR_FUZZ_TIMEOUT="${RAILWEAR_FUZZ_TIMEOUT:-1200}"
START=$SECONDS
lap() { echo "test_all.sh: $1 took $(( SECONDS - START )) s"; START=$SECONDS; }
cargo test --workspace
lap "cargo test"
echo "== win64 cross toolchain (tools/cross/setup.sh)"
bash tools/cross/setup.sh
lap "the cross toolchain setup"
echo "== build dist/RailWear.fmu for linux64 and win64"
cargo run -q -p fmubuild --release -- --platforms linux64,win64
lap "the FMU build (linux64, win64)"
# valgrind memcheck of the C API on the quick case (the driver sets it; every cycle builds the
# coupled model, ~5 s under memcheck): CI runs 3 cycles, `bash tools/valgrind.sh 100` (about 8
# minutes) the full count.
echo "== valgrind memcheck: ${RAILWEAR_VALGRIND_CYCLES:-3} instantiate/free cycles through the C API"
bash tools/valgrind.sh "${RAILWEAR_VALGRIND_CYCLES:-3}"
lap "valgrind"
echo "== win64 under wine against linux64 (tools/wine/test.sh)"
bash tools/wine/test.sh
lap "the wine tests"
echo "== python environment"
source tools/venv.sh
# ecospy's native library links libtbb.so.12 (Debian package libtbb12).
if ! ldconfig -p | grep -q 'libtbb\.so\.12'; then
    if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
        echo "test_all.sh: installing libtbb12 for ecospy"
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libtbb12
    else
        echo "test_all.sh: libtbb12 missing and not root: the ecospy test will fail" >&2
    fi
fi
echo "== pytest fmu_tests"
set +e
"$PY" -m pytest -q -p no:cacheprovider fmu_tests
rc=$?
set -e
lap "pytest"
if [ "$rc" = 5 ]; then
    echo "test_all.sh: pytest collected no tests: failing" >&2
    exit 1
fi
exit "$rc"
