#!/usr/bin/env bash
# Create (idempotently) the Python environment used to regenerate the Pinocchio fixtures.
#   venv: ${SYMDYN_VENV:-$HOME/.cache/symdyn/venv}
#   packages: pin==4.1.0 (Pinocchio), example-robot-data, numpy  (all from PyPI)
# Usage: PY=$(bash scripts/pyenv.sh | tail -n 1); "$PY" scripts/make_fixtures.py
# The last line printed is the venv's python path.
set -euo pipefail

VENV="${SYMDYN_VENV:-$HOME/.cache/symdyn/venv}"
PYTHON="${PYTHON:-python3}"

if [ ! -x "$VENV/bin/python" ]; then
    mkdir -p "$(dirname "$VENV")"
    "$PYTHON" -m venv "$VENV" >&2
fi

PY="$VENV/bin/python"

if "$PY" - <<'PYEOF' >/dev/null 2>&1
import importlib.metadata as md
import pinocchio, numpy
assert pinocchio.__version__ == "4.1.0", pinocchio.__version__
md.version("example-robot-data")  # 6.0.0 ships data only (cmeel.prefix/share/example-robot-data), no module
PYEOF
then
    echo "symdyn pyenv: pin 4.1.0, example-robot-data and numpy already installed" >&2
else
    echo "symdyn pyenv: installing pin==4.1.0 example-robot-data numpy into $VENV" >&2
    "$PY" -m pip install --quiet --upgrade pip >&2
    "$PY" -m pip install --quiet "pin==4.1.0" example-robot-data numpy >&2
    "$PY" -c "import importlib.metadata as md, pinocchio, numpy; print('pinocchio', pinocchio.__version__, 'numpy', numpy.__version__, 'example-robot-data', md.version('example-robot-data'))" >&2
fi

echo "$PY"
