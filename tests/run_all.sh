#!/usr/bin/env bash
# Runs every test of the project: formatting and lint gates, the Rust unit and integration
# tests, then the fmpy suite against the packaged FMU in a Python environment this script
# creates itself (target/pyenv, pinned versions from tests/python/requirements.txt).
#
# Usage: bash tests/run_all.sh        (from anywhere; works on a fresh clone)
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy (warnings are errors)"
cargo clippy --workspace --all-targets --quiet -- -D warnings

step "cargo doc (broken or private intra-doc links are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet

step "Rust tests"
cargo test --workspace

if compgen -G "tests/python/test_*.py" > /dev/null; then
    step "packaging the FMU"
    cargo run --release --quiet -p fmu-build

    step "Python environment (target/pyenv)"
    python=${PYTHON:-python3}
    if [ ! -x target/pyenv/bin/python ] || ! cmp -s tests/python/requirements.txt target/pyenv/requirements.txt; then
        rm -rf target/pyenv
        "$python" -m venv target/pyenv
        target/pyenv/bin/pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
        cp tests/python/requirements.txt target/pyenv/requirements.txt
    fi
    # The Dask runner of `railhunt sweep`, from this checkout (its pinned dependencies above).
    target/pyenv/bin/pip install --quiet --disable-pip-version-check --no-deps ./python

    step "fmpy and Dask tests"
    target/pyenv/bin/python -m pytest -q tests/python
fi
