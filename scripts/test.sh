#!/usr/bin/env bash
# scripts/test.sh — THE test command for symdyn (also what .ci/run executes).
#
# Runs scripts/setup.sh (installs whatever is missing), then, stopping at the first failure:
#   cargo fmt --check
#   cargo clippy --all-targets -- -D warnings
#   cargo build --target wasm32-unknown-unknown --lib
#   cargo test --release
#   wasm-pack test --node --release          (when src/ or tests/ use wasm_bindgen_test)
#   scripts/build-wasm.sh                    (when present: builds pkg/ and www/)
#   node --test tests/node/                  (when present)
#   node --test tests/e2e/                   (when present)
#   committed pkg/ matches the sources       (scripts/pkg-stamp.sh verify: the pkg/ this tree had before the
#                                            run — in CI the committed one, which scripts/start.sh serves — has
#                                            the stamp of the sources now and equals the fresh build; last, so
#                                            that a stale pkg/ still lets every other test run; the fix it prints:
#                                            bash scripts/refresh-pkg.sh --commit)
# and prints the seconds each step took, a summary table and the total test counts; with SYMDYN_REQUIRE_TOOLS=1
# (CI) a skipped node test or an ignored cargo test fails the run.
# Every cargo invocation is serialised with `flock /tmp/symdyn-cargo.lock` (other sessions
# on this 2-core machine use the same lock). Step logs: target/test-logs/<step>.log.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT" || exit 1

LOCK=/tmp/symdyn-cargo.lock
LOGDIR="$ROOT/target/test-logs"
mkdir -p "$LOGDIR"

STEP_NAMES=() STEP_STATUS=() STEP_SECS=()
T_START=$(date +%s.%N)

elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}'; }

# cargo through the shared lock; says so when it has to wait.
locked() {
    if ! flock -n "$LOCK" true 2>/dev/null; then
        echo "(waiting for $LOCK: another cargo build is running)"
    fi
    flock "$LOCK" "$@"
}

# Test counts from cargo/wasm-bindgen-test ("test result: ok. N passed; M failed; K ignored": #[ignore] and
# ignored doc tests, none today) and node's runner ("# pass N" / "ℹ pass N", skipped, todo).
TESTS_PASSED=0 TESTS_FAILED=0 TESTS_SKIPPED=0 TESTS_IGNORED=0
count_tests() {
    local log=$1 p f s g
    read -r p f s g < <(awk '
        /test result:/ {
            for (i = 1; i <= NF; i++) {
                if ($(i) ~ /^passed;?$/)  p += $(i-1)
                if ($(i) ~ /^failed;?$/)  f += $(i-1)
                if ($(i) ~ /^ignored;?$/) g += $(i-1)
            }
        }
        /^(# |ℹ )pass [0-9]+$/    { p += $NF }
        /^(# |ℹ )fail [0-9]+$/    { f += $NF }
        /^(# |ℹ )skipped [0-9]+$/ { s += $NF }
        /^(# |ℹ )todo [0-9]+$/    { s += $NF }
        END { printf "%d %d %d %d\n", p, f, s, g }' "$log")
    TESTS_PASSED=$((TESTS_PASSED + p)); TESTS_FAILED=$((TESTS_FAILED + f))
    TESTS_SKIPPED=$((TESTS_SKIPPED + s)); TESTS_IGNORED=$((TESTS_IGNORED + g))
}

# SYMDYN_REQUIRE_TOOLS set and not 0 (CI, .ci/run): nothing may be skipped.
require_tools() { [ -n "${SYMDYN_REQUIRE_TOOLS:-}" ] && [ "${SYMDYN_REQUIRE_TOOLS}" != 0 ]; }

summary() {
    echo
    echo "================ symdyn test summary ================"
    printf '%-40s %-6s %8s\n' STEP STATUS SECONDS
    local i
    for i in "${!STEP_NAMES[@]}"; do
        printf '%-40s %-6s %8s\n' "${STEP_NAMES[$i]}" "${STEP_STATUS[$i]}" "${STEP_SECS[$i]}"
    done
    printf '%-40s %-6s %8s\n' "total" "" "$(elapsed "$T_START")"
    echo "====================================================="
}

# step NAME CMD...: run CMD (output shown and kept in target/test-logs), record its time;
# on failure print the summary and exit with CMD's status.
step() {
    local name=$1; shift
    local log="$LOGDIR/$(printf '%s' "$name" | tr -c 'A-Za-z0-9._-' '_').log"
    echo
    echo "==> $name"
    local t0 rc
    t0=$(date +%s.%N)
    "$@" 2>&1 | tee "$log"
    rc=${PIPESTATUS[0]}
    local secs
    secs=$(elapsed "$t0")
    count_tests "$log"
    STEP_NAMES+=("$name"); STEP_SECS+=("$secs")
    if [ "$rc" -ne 0 ]; then
        STEP_STATUS+=("FAIL")
        echo "<== $name: FAILED (exit $rc) after ${secs}s — full log: ${log#"$ROOT"/}"
        summary
        echo "test.sh: FAILED at step '$name' (exit $rc)"
        exit "$rc"
    fi
    STEP_STATUS+=("ok")
    echo "<== $name: ok (${secs}s)"
}

skip() {
    echo
    echo "==> $1: skipped ($2)"
    STEP_NAMES+=("$1"); STEP_STATUS+=("skip"); STEP_SECS+=("-")
}

# The pkg/ of this tree as it is before anything builds (in CI: the committed one), for the last step.
PKG_BEFORE="$ROOT/target/pkg-before-test"
rm -rf "$PKG_BEFORE"
[ -d pkg ] && cp -a pkg "$PKG_BEFORE"

# setup.sh runs as its own process (so its set -e holds); then take its PATH
# (node_modules/.bin for wasm-opt, ~/.cargo/bin) into this shell.
step "setup (scripts/setup.sh)" bash scripts/setup.sh
# shellcheck source=scripts/setup.sh
source scripts/setup.sh --env-only

step "cargo fmt --check" locked cargo fmt --check
step "cargo clippy --all-targets -D warnings" locked cargo clippy --all-targets -- -D warnings
step "cargo build wasm32 --lib" locked cargo build --target wasm32-unknown-unknown --lib
step "cargo test --release" locked cargo test --release

if grep -rqs wasm_bindgen_test src tests; then
    step "wasm-pack test --node --release" locked wasm-pack test --node --release
else
    skip "wasm-pack test --node --release" "no wasm_bindgen_test in src/ or tests/"
fi

# build-wasm.sh takes the cargo lock itself (flock is not re-entrant: wrapping it here would
# deadlock), so it is run as is.
if [ -f scripts/build-wasm.sh ]; then
    step "scripts/build-wasm.sh" bash scripts/build-wasm.sh
else
    skip "scripts/build-wasm.sh" "not present"
fi

if [ -d tests/node ]; then
    step "node --test tests/node/" node --test tests/node/
else
    skip "node --test tests/node/" "no tests/node/"
fi

if [ -d tests/e2e ]; then
    step "node --test tests/e2e/" node --test tests/e2e/
else
    skip "node --test tests/e2e/" "no tests/e2e/"
fi

if [ -f scripts/build-wasm.sh ]; then
    step "committed pkg/ matches the sources" bash scripts/pkg-stamp.sh verify "$PKG_BEFORE" pkg
else
    skip "committed pkg/ matches the sources" "no scripts/build-wasm.sh"
fi

summary
echo "tests: ${TESTS_PASSED} passed, ${TESTS_FAILED} failed, ${TESTS_SKIPPED} skipped, ${TESTS_IGNORED} ignored (cargo)"
# With SYMDYN_REQUIRE_TOOLS every test runs: a node skip or todo, or an #[ignore]d cargo test, fails the run
# (the test files already fail on a missing tool; this catches a skip that does not ask skipUnless).
if require_tools && [ $((TESTS_SKIPPED + TESTS_IGNORED)) -gt 0 ]; then
    echo "test.sh: FAILED: SYMDYN_REQUIRE_TOOLS is set and ${TESTS_SKIPPED} node tests were skipped, ${TESTS_IGNORED} cargo tests ignored (see target/test-logs/)"
    exit 1
fi
