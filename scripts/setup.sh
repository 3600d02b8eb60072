#!/usr/bin/env bash
# scripts/setup.sh — install what symdyn's build and tests need, idempotently.
#
#   scripts/setup.sh                    everything the tests need (scripts/test.sh runs this); prints
#                                       "ok X" / "installing X"
#   scripts/setup.sh --main             only what the main job needs (scripts/start.sh with the committed
#                                       pkg/): the npm devDependencies (katex, three, urdf-loader for the page);
#                                       seconds to ~1 minute on a fresh machine
#   scripts/setup.sh --wasm             --main plus what building pkg/ needs: rustup target wasm32,
#                                       wasm-pack, wasm-bindgen-cli (~10 minutes of cargo install when missing)
#   source scripts/setup.sh [--main|--wasm]  same, then exports PATH (node_modules/.bin for wasm-opt,
#                                       ~/.cargo/bin) into the calling shell
#   source scripts/setup.sh --env-only  only export PATH, install nothing
#
# Items (all): rustup target wasm32-unknown-unknown, rustfmt + clippy, wasm-pack,
# wasm-bindgen-cli 0.2.130, apt chromium/octave/libeigen3-dev, npm devDependencies
# (binaryen 132 = wasm-opt, katex, three, urdf-loader, playwright-core, ...), python3 numpy, the Pinocchio
# venv (scripts/pyenv.sh) + cmeel-urdfdom-headers. When everything is present it takes seconds.
#
# Every cargo command is serialised with `flock /tmp/symdyn-cargo.lock`.
# Install logs go to ${SYMDYN_SETUP_LOGS:-/tmp/symdyn-setup-logs}; the tail is printed on failure.

_symdyn_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

_symdyn_env() {
    local d
    for d in "${CARGO_HOME:-$HOME/.cargo}/bin" "$_symdyn_root/node_modules/.bin"; do
        case ":$PATH:" in *":$d:"*) ;; *) PATH="$d:$PATH" ;; esac
    done
    export PATH
}

_symdyn_setup() (
    set -euo pipefail
    cd "$_symdyn_root"
    _symdyn_env

    # what to install: main (page + CLI), wasm (main + the wasm build tools), all (everything for tests)
    local mode=all
    case "${1:-}" in
        "") ;;
        --main) mode=main ;;
        --wasm) mode=wasm ;;
        *) echo "setup.sh: unknown option $1 (--main, --wasm, --env-only)" >&2; return 2 ;;
    esac
    want() { # want wasm|tests: is this group of items installed in this mode?
        case "$1" in
            wasm) [ "$mode" != main ] ;;
            tests) [ "$mode" = all ] ;;
        esac
    }

    local t0 logs lock
    t0=$(date +%s.%N)
    logs="${SYMDYN_SETUP_LOGS:-/tmp/symdyn-setup-logs}"
    lock=/tmp/symdyn-cargo.lock
    mkdir -p "$logs"

    WASM_BINDGEN_VERSION=0.2.130
    APT_PACKAGES=(chromium octave libeigen3-dev texlive-latex-base texlive-latex-recommended)

    # run_logged NAME CMD...: run CMD with output in $logs/NAME.log; on failure show its tail.
    run_logged() {
        local name=$1; shift
        local log="$logs/$name.log" s rc=0
        s=$(date +%s)
        "$@" >"$log" 2>&1 || rc=$?
        if [ "$rc" -ne 0 ]; then
            echo "setup: FAILED installing $name (exit $rc); last lines of $log:" >&2
            tail -n 30 "$log" >&2
            return "$rc"
        fi
        echo "  done $name in $(( $(date +%s) - s ))s"
    }

    as_root() {
        if [ "$(id -u)" -eq 0 ]; then "$@"
        elif command -v sudo >/dev/null 2>&1; then sudo "$@"
        else echo "setup: need root (or sudo) for: $*" >&2; return 1
        fi
    }

    # --- Rust toolchain pieces (rustup) -------------------------------------------------
    if ! want wasm; then
        :
    elif rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
        echo "ok rustup target wasm32-unknown-unknown"
    else
        echo "installing rustup target wasm32-unknown-unknown"
        run_logged rustup-target-wasm32 rustup target add wasm32-unknown-unknown
    fi

    local comps comp comp_list=()
    if want tests; then
        comps=$(rustup component list --installed 2>/dev/null || true)
        comp_list=(rustfmt clippy)
    fi
    for comp in ${comp_list[@]+"${comp_list[@]}"}; do
        if grep -q "^$comp" <<<"$comps"; then
            echo "ok rustup component $comp"
        else
            echo "installing rustup component $comp"
            run_logged "rustup-$comp" rustup component add "$comp"
        fi
    done

    # --- cargo-installed tools ----------------------------------------------------------
    if ! want wasm; then
        :
    elif command -v wasm-pack >/dev/null 2>&1; then
        echo "ok wasm-pack ($(wasm-pack --version 2>/dev/null | head -n1))"
    else
        echo "installing wasm-pack (cargo install, several minutes; log $logs/wasm-pack.log)"
        run_logged wasm-pack flock "$lock" cargo install wasm-pack
    fi

    if ! want wasm; then
        :
    elif wasm-bindgen --version 2>/dev/null | grep -q " $WASM_BINDGEN_VERSION\$"; then
        echo "ok wasm-bindgen-cli $WASM_BINDGEN_VERSION"
    else
        echo "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (cargo install, several minutes; log $logs/wasm-bindgen-cli.log)"
        run_logged wasm-bindgen-cli flock "$lock" cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
    fi

    # --- Debian packages ----------------------------------------------------------------
    local pkg missing=()
    want tests || APT_PACKAGES=()
    for pkg in ${APT_PACKAGES[@]+"${APT_PACKAGES[@]}"}; do
        if dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
            echo "ok apt $pkg"
        else
            echo "installing apt $pkg"
            missing+=("$pkg")
        fi
    done
    if [ "${#missing[@]}" -gt 0 ]; then
        run_logged apt-get-update as_root env DEBIAN_FRONTEND=noninteractive apt-get update
        run_logged apt-get-install as_root env DEBIAN_FRONTEND=noninteractive \
            apt-get install -y --no-install-recommends "${missing[@]}"
    fi

    # --- npm devDependencies (root package.json) ----------------------------------------
    # Reinstalled when node_modules is missing or package.json / package-lock.json / node
    # changed since the last install (stamp file inside node_modules).
    local stamp_file=node_modules/.symdyn-setup-stamp stamp
    stamp=$( { cat package.json package-lock.json 2>/dev/null; node --version; } | sha256sum | cut -d' ' -f1)
    if [ -x node_modules/.bin/wasm-opt ] && [ "$(cat "$stamp_file" 2>/dev/null)" = "$stamp" ]; then
        echo "ok npm devDependencies ($(node_modules/.bin/wasm-opt --version | head -n1))"
    else
        if [ -f package-lock.json ]; then
            echo "installing npm devDependencies (npm ci)"
            run_logged npm npm ci --no-audit --no-fund
        else
            echo "installing npm devDependencies (npm install)"
            run_logged npm npm install --no-audit --no-fund
            stamp=$( { cat package.json package-lock.json 2>/dev/null; node --version; } | sha256sum | cut -d' ' -f1)
        fi
        echo "$stamp" >"$stamp_file"
    fi
    if want wasm && ! wasm-opt --version 2>/dev/null | grep -q "version 132"; then
        echo "setup: wasm-opt on PATH is not binaryen 132: $(command -v wasm-opt || echo none)" >&2
        return 1
    fi

    # --- Python -------------------------------------------------------------------------
    if ! want tests; then
        echo "setup ($mode): done in $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}')s"
        return 0
    fi
    export PIP_ROOT_USER_ACTION=ignore PIP_DISABLE_PIP_VERSION_CHECK=1
    if python3 -c 'import numpy' >/dev/null 2>&1; then
        echo "ok python3 numpy"
    else
        echo "installing python3 numpy"
        run_logged python3-numpy python3 -m pip install numpy
    fi

    if [ -f scripts/pyenv.sh ]; then
        local py rc=0
        py=$(bash scripts/pyenv.sh 2>"$logs/pyenv.log" | tail -n 1) || rc=$?
        if [ "$rc" -ne 0 ] || [ ! -x "$py" ]; then
            echo "setup: FAILED: scripts/pyenv.sh (exit $rc); last lines of $logs/pyenv.log:" >&2
            tail -n 30 "$logs/pyenv.log" >&2
            return 1
        fi
        if grep -q installing "$logs/pyenv.log"; then
            echo "installing python venv (scripts/pyenv.sh) -> done: $py"
        else
            echo "ok python venv ($py)"
        fi
        if "$py" -c "import importlib.metadata as m; m.version('cmeel-urdfdom-headers')" >/dev/null 2>&1; then
            echo "ok venv cmeel-urdfdom-headers"
        else
            echo "installing venv cmeel-urdfdom-headers"
            run_logged cmeel-urdfdom-headers "$py" -m pip install cmeel-urdfdom-headers
        fi
    else
        echo "skip python venv (scripts/pyenv.sh not present)"
    fi

    echo "setup: done in $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}')s"
)

if [ "${BASH_SOURCE[0]}" != "$0" ]; then
    # Sourced: install (unless --env-only), then export the environment into the caller.
    # The install runs as its own bash process so that `set -e` holds even when the caller
    # sources this file in an `if`/`||` context (where bash would silently disable it).
    if [ "${1:-}" != "--env-only" ]; then
        bash "$_symdyn_root/scripts/setup.sh" "$@" || return $?
    fi
    _symdyn_env
else
    _symdyn_setup "$@"
fi
