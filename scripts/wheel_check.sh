#!/usr/bin/env bash
# Prove that the wheel works on its own: build it, install it into a throw-away venv outside the
# checkout, and run the bank commands from a directory that is not the checkout.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
py="${PYTHON:-python3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# build from the tracked files only (what a fresh clone has), away from the checkout's build/
mkdir "$work/src"
git -C "$root" ls-files -z | (cd "$root" && tar --null -T - -cf -) | tar -C "$work/src" -xf -
"$py" -m pip wheel --quiet --no-deps -w "$work/dist" "$work/src"
"$py" -m venv "$work/venv"
"$work/venv/bin/python" -m pip install --quiet "$work"/dist/robocalc-*.whl

cd "$work"
rc="$work/venv/bin/robocalc"
# the installed package, not the checkout
"$work/venv/bin/python" -c "import robocalc, sys; sys.exit(robocalc.__file__.startswith('$root'))"
n="$("$rc" exercise list --json | "$work/venv/bin/python" -c 'import json,sys; print(len(json.load(sys.stdin)["value"]))')"
test "$n" -ge 40 || { echo "wheel: only $n exercises in the bank"; exit 1; }
cp "$root/answers/samples/01-all-right.toml" sample.toml
"$rc" check sample.toml > check.txt
"$rc" robots stanford > /dev/null
echo "wheel check: robocalc from the wheel lists $n exercises and grades a sample outside the checkout"
