#!/usr/bin/env bash
# Runs the benchmark suite: gearlab beside numpy/scipy in one run (`cargo bench --bench compare`), writes
# bench/RESULTS.md. Installs numpy and scipy with pip when missing. Pass --quick for 1/10 sizes.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -c "import numpy, scipy" 2>/dev/null || python3 -m pip install -q numpy scipy
cargo build --release
cargo bench --bench compare -- "$@"
