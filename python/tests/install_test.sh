#!/usr/bin/env bash
# The install is whole and movable: `cmake --install` into a prefix, the prefix moved elsewhere,
# then the installed program finds the shipped data (demo-gen of a shipped strategy, learn with
# the default segmenter, bench's default suite, view and report with the installed viewer script)
# and python3 imports the installed package, finds the same data, plans and views. Nothing of the
# source or build tree is used.
#   install_test.sh BUILD_DIR PYTHON
set -euo pipefail
build=$1
python=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/installed" >/dev/null
mv "$tmp/installed" "$tmp/moved"
prefix=$tmp/moved
cd "$tmp"
data=$prefix/share/stratagem/data
"$prefix/bin/stratagem" demo-gen "$data/strategies/d2_3_slide.yaml" --n 2 -o demos >/dev/null
"$prefix/bin/stratagem" learn demos/*.csv -o learned.yaml 2>/dev/null | tail -1
"$prefix/bin/stratagem" bench --experiments D2.3 --planners tdcsp-birrt --runs 1 --json bench.json | tail -1
"$prefix/bin/stratagem" report bench.json -o bench.html | tail -1
site=$(find "$prefix/lib" -type d -name dist-packages | head -1)
PYTHONPATH=$site "$python" - "$prefix" <<'PY'
import sys
from pathlib import Path
import stratagem
prefix = Path(sys.argv[1])
assert Path(stratagem.__file__).is_relative_to(prefix), stratagem.__file__
assert stratagem.data_dir().resolve() == (prefix / "share/stratagem/data").resolve(), stratagem.data_dir()
plan = stratagem.plan(stratagem.data_dir() / "strategies/d2_3_slide.yaml", seed=1)
assert "<script id=\"stratagem-data\"" in stratagem.view(stratagem.data_dir() / "strategies/d2_3_slide.yaml", plan)
assert plan.solved and stratagem.check(stratagem.data_dir() / "strategies/d2_3_slide.yaml", plan)
print("installed package plans:", plan)
PY
