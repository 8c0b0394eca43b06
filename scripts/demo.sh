#!/usr/bin/env bash
# `make demo`: a short tour of the calculator on the book's examples, then the main job —
# grading the bundled answer files (answers/samples/) into a gradebook.
set -u
cd "$(dirname "$0")/.."
RC=".venv/bin/robocalc"
OUT="out/demo"
mkdir -p "$OUT"

show() {  # print the command as a student would type it, then run it
  printf '\n\033[1m$ robocalc %s\033[0m\n' "$*"
  "$RC" "$@"
}

echo "== robocalc: a tour of chapter 2 =="
show chain 'rot(z,90)' 'rot(y,90)' 'trans(4,-3,7)' --apply 7,3,2
show axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]'
show euler '[-0.1268 -0.78 0.6124; 0.9268 0.1268 0.3535; -0.3535 0.6124 0.7071]'
show rpy '[-0.1268 -0.78 0.6124; 0.9268 0.1268 0.3535; -0.3535 0.6124 0.7071]' --lang mk
show coords spherical --inverse 4,8,5
show fk stanford 30,60,0.8,40,50,20
show ik planar-2r --xy 1.2,0.5

echo
echo "== Chapter 5: trajectory planning =="
show traj cubic 30 75 --tf 5 --at 1,2,3,4                  # example 5.2: rest to rest
show traj poly 'q(0)=1' 'dq(0)=1' 'dq(1)=-1' 'ddq(1)=2' --degree 2   # exercise 5.2: impossible, and why
show traj lspb 10 60 --tf 6 --omega 10 --samples 7        # example 5.6, (5.123) corrected

echo
echo "== Plots (one of each kind, into $OUT/; docs/commands/ch5-plots.md) =="
# joint trajectory: q, q̇, q̈ against t (other trajectory commands draw the same kind of plot)
show traj linear 15 45 --tf 10 --plot "$OUT/traj-linear.png"
# workspace: the tips of the Puma 560 over its joint limits (exercise 1.10)
show workspace puma560 --samples 20000 --plot "$OUT/workspace-puma560.png"
# workspace in the terminal: a planar arm and its annulus (§1.12)
show workspace planar-2r --param l1=3,l2=1 --samples 3000 --plot -
# joint trajectory through via points (example 5.3): the acceleration jumps at t = 5
show traj via 0,5,8 30,75,105 --plot "$OUT/traj-via.png"
# Cartesian path: the line of example 5.7 with IK at every point, against table 5.2's joint-space cubic
show traj line planar-2r 1.366,1.366 -1.366,1.366 --segments 10 --compare-joint-space '30,30;150,-30' \
     --plot "$OUT/traj-line.png"

echo
echo "== Grading the bundled answer files (answers/samples/) =="
"$RC" grade answers/samples --out "$OUT/gradebook.csv" --jsonl "$OUT/gradebook.jsonl" \
      --reports "$OUT/reports" --summary "$OUT/summary.csv"
status=$?
# exit 1 means "not every student got everything right", which is what a batch looks like
if [ "$status" -gt 1 ]; then exit "$status"; fi
# the line above ("N of 8 files not correct") is the expected outcome, not a failure of the demo
echo "(as expected: the samples contain deliberate mistakes, one kind per file, to show the feedback)"
echo
echo "gradebook ($OUT/gradebook.csv), totals:"
python3 - "$OUT/gradebook.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], encoding="utf-8")))
print(f"  {'student':<8} {'name':<20} {'status':<10} {'score':>7} {'max':>5} {'%':>7}")
for r in rows:
    print(f"  {r['student']:<8} {r['name'][:20]:<20} {r['status']:<10} {r['total']:>7} {r['max']:>5} {r['percent']:>7}")
PY
echo
echo "one student's feedback (robocalc check answers/samples/03-missing-branch-and-sign.toml):"
"$RC" check answers/samples/03-missing-branch-and-sign.toml || true
echo "(as expected: this sample leaves out a branch and flips a sign on purpose)"
echo
echo "reports: $OUT/reports/   item analysis: $OUT/summary.csv   JSON lines: $OUT/gradebook.jsonl"
exit 0
