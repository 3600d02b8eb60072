# Sourced by the bench scripts that link Pinocchio (scripts/bench_rnea.sh, bench_floating.sh, bench_motion.sh):
# the pin wheel's headers, compile definitions and libraries. Sets PY (the venv's python), PREFIX (the wheel's
# cmeel.prefix), EIGEN, CXXFLAGS and LIBS (arrays). Needs `log`; installs cmeel-urdfdom-headers and any packages
# in PIN_EXTRA_PACKAGES once, and Debian's libeigen3-dev when no Eigen headers are found.
PY=$(bash scripts/pyenv.sh | tail -n 1)
for pkg in cmeel-urdfdom-headers ${PIN_EXTRA_PACKAGES:-}; do
    if ! "$PY" -c "import importlib.metadata as md; md.version('$pkg')" >/dev/null 2>&1; then
        log "installing $pkg"
        "$PY" -m pip install --quiet "$pkg" >&2
    fi
done
PREFIX=$("$PY" -c "import cmeel, sys; print(cmeel.__path__[0])" 2>/dev/null || true)
if [ -z "$PREFIX" ] || [ ! -d "$PREFIX/include/pinocchio" ]; then
    PREFIX="$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
fi
[ -f "$PREFIX/include/pinocchio/algorithm/rnea.hpp" ] || { log "no Pinocchio headers under $PREFIX"; exit 1; }
EIGEN=""
for d in "$PREFIX/include/eigen3" /usr/include/eigen3; do
    [ -f "$d/Eigen/Core" ] && { EIGEN="$d"; break; }
done
if [ -z "$EIGEN" ]; then
    log "installing Debian's libeigen3-dev"
    if [ "$(id -u)" = 0 ]; then apt-get install -y -qq libeigen3-dev >&2; else sudo apt-get install -y -qq libeigen3-dev >&2; fi
    EIGEN=/usr/include/eigen3
fi
# Compile definitions of pinocchio::pinocchio_headers, _default and _parsers (without collision: not used here).
PIN_TARGETS="$PREFIX/lib/cmake/pinocchio/pinocchioTargets.cmake"
DEFS=()
for tgt in pinocchio_headers pinocchio_default pinocchio_parsers; do
    line=$(awk -v t="pinocchio::$tgt" '$0 ~ "add_library\\(" t " " {f=1} f && /INTERFACE_COMPILE_DEFINITIONS/ {print; exit}' "$PIN_TARGETS" \
           | sed -E 's/.*INTERFACE_COMPILE_DEFINITIONS "([^"]*)".*/\1/')
    IFS=';' read -r -a parts <<< "$line"
    for p in "${parts[@]}"; do
        case "$p" in ''|*'$<'*|*'>'*|PINOCCHIO_WITH_COLLISION|PINOCCHIO_WITH_HPP_FCL) ;; *) DEFS+=("-D$p") ;; esac
    done
done
mapfile -t DEFS < <(printf '%s\n' "${DEFS[@]}" | awk '!seen[$0]++')
# no -march=native: the wheel's prebuilt URDF parser and Eigen's alignment would disagree
CXXFLAGS=(-O3 -DNDEBUG -std=c++17 "${DEFS[@]}" -I"$PREFIX/include" -I"$PREFIX/include/pinocchio/deprecated"
          -I"$PREFIX/include/urdfdom_headers" -I"$PREFIX/include/urdfdom" -isystem "$EIGEN")
LIBS=(-L"$PREFIX/lib" -Wl,-rpath,"$PREFIX/lib" -lpinocchio_parsers -lpinocchio_default)
