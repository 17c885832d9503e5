#!/usr/bin/env bash
# The hostile cases of docs/reliability.md, each run against a built swarmsim binary and
# printed as a Markdown table row: case | what the binary did | pass or FAIL.
#
#   scripts/reliability_cases.sh [path/to/swarmsim]   (default: target/release/swarmsim)
#
# Exits non-zero when any case fails. Python cases run only when `python3 -c "import
# swarmsim"` works; otherwise they are listed as skipped.
set -u

BIN=$(realpath "${1:-target/release/swarmsim}")
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2
FAILED=0

# row CASE OUTCOME RESULT: one table row; OUTCOME is shortened to one line.
row() {
    local outcome
    outcome=$(printf '%s' "$2" | tr '\n|' ' /' | sed 's/  */ /g' | cut -c1-150)
    printf '| %s | %s | %s |\n' "$1" "$outcome" "$3"
    [ "$3" = pass ] || [ "$3" = skipped ] || FAILED=1
}

# check CASE CONDITION OUTCOME: pass when the shell CONDITION holds.
check() {
    if eval "$2"; then row "$1" "$3" pass; else row "$1" "$3" FAIL; fi
}

# run_err ARGS...: runs the binary, sets RC and ERR (stderr), OUT (stdout).
run_err() {
    OUT=$("$BIN" "$@" 2>"$WORK/.stderr")
    RC=$?
    ERR=$(cat "$WORK/.stderr")
}

cat >base.toml <<'EOF'
name = "cases"
[simulation]
dt = 0.01
duration = 2.0
seed = 1
record_every = 10
[robot]
radius = 0.1
mass = 1.0
sensing_range = 0.5
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]
[[robots]]
position = [-1.0, 0.05]
[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.3
[expect]
"collisions.robot_obstacle" = 0
EOF
cat >campaign.toml <<'EOF'
scenario = "base.toml"
[[axis]]
key = "controller.p"
values = [0.3, 0.4]
EOF

echo "| case | today's behaviour | result |"
echo "|---|---|---|"

# --- 1. No command destroys what it did not make ------------------------------------
mkdir -p unrel/sub && echo keep >unrel/a.txt
run_err run base.toml --out unrel --force --quiet
check "1 run --out DIR --force, DIR holds other files" \
    '[ $RC -ne 0 ] && [ -f unrel/a.txt ] && [ -d unrel/sub ]' "exit $RC: $ERR"

mkdir -p inner && cp base.toml inner/
ERR=$(cd inner && "$BIN" run base.toml --out ../inner --force --quiet 2>&1)
RC=$?
check "1 run --out ../inner --force from inside inner/" \
    '[ $RC -ne 0 ] && [ -f inner/base.toml ]' "exit $RC: $ERR"

mkdir -p d2 && cp base.toml d2/ && echo n >d2/notes.txt && mkdir -p d2/.git
run_err run d2/base.toml --out d2 --force --quiet
check "1 run d2/base.toml --out d2 --force" \
    '[ $RC -ne 0 ] && [ -f d2/base.toml ] && [ -f d2/notes.txt ] && [ -d d2/.git ]' "exit $RC: $ERR"

run_err sweep campaign.toml --out camp --quiet
sed 's/0.3, 0.4/0.2/' campaign.toml >b.toml
cp camp/campaign.json camp.json.before
run_err sweep b.toml --out camp --quiet
check "1 sweep B.toml --out X holding campaign A" \
    '[ $RC -ne 0 ] && cmp -s camp/campaign.json camp.json.before' "exit $RC: $ERR"

sed 's/duration = 2.0/duration = 5000.0/' base.toml >slow.toml
cat >slowc.toml <<'EOF'
scenario = "slow.toml"
replicates = 8
[[axis]]
key = "controller.p"
values = [0.3, 0.4]
EOF
"$BIN" sweep slowc.toml --out locked --quiet --jobs 1 >/dev/null 2>&1 &
FIRST=$!
sleep 1.5
run_err sweep slowc.toml --out locked --quiet --jobs 1
kill -TERM $FIRST 2>/dev/null
wait $FIRST 2>/dev/null
check "1 two sweeps into one --out at once" \
    '[ $RC -ne 0 ] && grep -q "$FIRST" <<<"$ERR"' "exit $RC: $ERR"

run_err run base.toml --out conv --quiet
run_err convert conv --to parquet
head -3 conv/trajectory.csv >conv/t.csv && mv conv/t.csv conv/trajectory.csv
run_err convert conv --to parquet --replace
check "1 convert with a stale trajectory.csv beside trajectory.parquet" \
    '[ $RC -ne 0 ] && [ -f conv/trajectory.parquet ] && grep -q trajectory.csv <<<"$ERR"' "exit $RC: $ERR"

run_err run base.toml --out conv2 --quiet
sed -i '3s/^\([^,]*\),\([^,]*\),[^,]*,/\1,\2,1e999,/' conv2/trajectory.csv
cp conv2/trajectory.csv conv2.before
run_err convert conv2 --to parquet --replace
check "1 convert a record holding 1e999" \
    '[ $RC -ne 0 ] && cmp -s conv2/trajectory.csv conv2.before && [ ! -e conv2/trajectory.parquet ]' "exit $RC: $ERR"

cp campaign.toml campaign.keep
run_err sweep plan campaign.toml --slurm campaign.toml
check "1 sweep plan --slurm onto its own campaign file" \
    '[ $RC -ne 0 ] && cmp -s campaign.toml campaign.keep' "exit $RC: $ERR"
cp base.toml base.keep
run_err test base.toml --junit base.toml
check "1 test --junit onto the tested scenario" \
    '[ $RC -ne 0 ] && cmp -s base.toml base.keep' "exit $RC: $ERR"
run_err replay conv --out conv/summary.json
check "1 replay --out onto a file of the run" \
    '[ $RC -ne 0 ] && grep -q "\"version\"\|swarmsim" conv/summary.json' "exit $RC: $ERR"

# --- 2. What a run reads back is what it wrote -------------------------------------
sed 's/duration = 2.0/duration = 600.0/; s/^record_every = 10/record_every = 10\n[output]\ncheckpoint_every = 1.0/' base.toml >ck.toml
sed -i 's/^\[output\]$/[output]/' ck.toml
timeout -s KILL 0.5 "$BIN" run ck.toml --out ckrun --quiet >/dev/null 2>&1
CKPT=$(ls .ckrun.partial-*/checkpoint.bin 2>/dev/null | head -1)
if [ -n "$CKPT" ]; then
    python3 - "$CKPT" <<'EOF'
import sys
p = sys.argv[1]
b = bytearray(open(p, "rb").read())
b[min(6000, len(b) - 1)] ^= 0x10
open(p, "wb").write(bytes(b))
EOF
    run_err run ck.toml --resume ckrun --quiet
    check "2 resume from a checkpoint with one bit flipped" \
        '[ $RC -ne 0 ] && grep -q checkpoint.bin <<<"$ERR"' "exit $RC: $ERR"
else
    row "2 resume from a checkpoint with one bit flipped" "the killed run left no checkpoint (killed too early)" FAIL
fi

run_err sweep campaign.toml --out shards --shard 0/2 --quiet
sed 's/0.3, 0.4/0.35, 0.4/' campaign.toml >campaign.toml.new && mv campaign.toml.new campaign.toml
run_err sweep campaign.toml --out shards --shard 1/2 --quiet
run_err sweep merge shards
check "2 sweep merge after the campaign was edited between shards" \
    '[ $RC -ne 0 ] && grep -qi stale <<<"$ERR$OUT"' "exit $RC: $ERR"
cp campaign.keep campaign.toml

run_err sweep campaign.toml --out redo --quiet
echo '{ broken' >redo/runs/r00000/summary.json
run_err sweep campaign.toml --out redo --quiet
check "2 a run whose summary.json does not parse is redone" \
    '[ $RC -eq 0 ] && python3 -c "import json; json.load(open(\"redo/runs/r00000/summary.json\"))"' "exit $RC: $ERR"

sed -i 's/k = 1.0/k = 2.0/' base.toml
run_err sweep plot redo --x controller.p --metric trapped.count --check p_max_geometric --out redo.png
check "2 sweep plot --check after the base scenario changed" \
    'grep -qi "another scenario" <<<"$ERR$OUT"' "exit $RC: $ERR"
cp base.keep base.toml

timeout -s KILL 0.5 "$BIN" run ck.toml --out ckrun2 --quiet >/dev/null 2>&1
{ echo "# a comment"; sed 's/^k = 1.0/k   =   1.00   # gain/' ck.toml; } >ck2.toml && mv ck2.toml ck.toml
run_err run ck.toml --out ckrun2 --resume --seed 1 --duration 600 --quiet
check "2 resume with equal --seed/--duration and a re-commented scenario" \
    '[ $RC -eq 0 ]' "exit $RC: ${ERR:-completed}"

# --- 3. Every input is bounded ------------------------------------------------------
for spec in "num = 1000000000|start = 0.1\nstop = 1.0\nnum = 1000000000" \
    "replicates = 1e12|replicates = 1000000000000"; do
    name=${spec%%|*}
    body=${spec#*|}
    if [ "$name" = "replicates = 1e12" ]; then
        printf 'scenario = "base.toml"\n%b\n[[axis]]\nkey = "controller.p"\nvalues = [0.3]\n' "$body" >big.toml
    else
        printf 'scenario = "base.toml"\n[[axis]]\nkey = "controller.p"\n%b\n' "$body" >big.toml
    fi
    run_err sweep plan big.toml
    check "3 campaign $name" \
        '[ $RC -ne 0 ] && grep -q "1,000,000\|1000000\|at most" <<<"$ERR" && ! grep -q "memory allocation" <<<"$ERR"' "exit $RC: $ERR"
done
printf 'scenario = "base.toml"\n[[axis]]\nkey = "controller.p"\nstart = 0.1\nstop = 1.0\nnum = 100000\n[[axis]]\nkey = "controller.k"\nstart = 0.1\nstop = 1.0\nnum = 100000\n' >grid.toml
run_err sweep plan grid.toml
check "3 campaign grid 10^5 x 10^5" '[ $RC -ne 0 ] && ! grep -q "memory allocation" <<<"$ERR"' "exit $RC: $ERR"

printf 'scenario = "/dev/zero"\n[[axis]]\nkey = "controller.p"\nvalues = [0.3]\n' >devzero.toml
run_err sweep plan devzero.toml
check '3 campaign scenario = "/dev/zero"' '[ $RC -ne 0 ]' "exit $RC: $ERR"
run_err sweep plan /dev/zero
check "3 sweep /dev/zero" '[ $RC -ne 0 ]' "exit $RC: $ERR"

sed 's/^sensing_range = 0.5/sensing_range = 0.5\n[robot.noise]\nforce_bias_sigma = 1e300/' base.toml >noise.toml
run_err run noise.toml --out noise --quiet
check "3 force_bias_sigma = 1e300" '[ $RC -ne 0 ] && grep -q "1e300" <<<"$ERR"' "exit $RC: $ERR"
sed 's/^sensing_range = 0.5/sensing_range = 0.5\n[robot.noise]\nrange_sigma = 1e308/' base.toml >noise2.toml
run_err run noise2.toml --out noise2 --quiet
check "3 range_sigma = 1e308" '[ $RC -ne 0 ] && ! grep -q "inf" <<<"$ERR"' "exit $RC: $ERR"

printf 'scenario = "base.toml"\n[[axis]]\nkey = "spawn.0.count"\nstart = 1\nstop = 2\nnum = 5\n' >intround.toml
sed 's/^\[\[robots\]\]/[[spawn]]\nkind = "grid"\ncount = 1\nmin = [-3.0, -1.0]\nmax = [-2.0, 1.0]\nmin_spacing = 0.3\n[[robots]]/' base.toml >spawnbase.toml
sed -i 's/base.toml/spawnbase.toml/' intround.toml
run_err sweep plan intround.toml
check "3 integer range that rounds to repeated values" \
    '[ $RC -ne 0 ] || grep -qi "repeat\|warning" <<<"$ERR"' "exit $RC: $ERR"

sed 's/^radius = 0.1/radius = 1e-300/' base.toml >tinyr.toml
run_err run tinyr.toml --out tinyr --quiet
check "3 robot radius = 1e-300 (and printed without 300 digits)" \
    '[ $RC -ne 0 ] && ! grep -q "0000000000" <<<"$ERR"' "exit $RC: $ERR"
sed 's/^mass = 1.0/mass = 1e300/' base.toml >hugem.toml
run_err run hugem.toml --out hugem --quiet
check "3 robot mass = 1e300" '[ $RC -ne 0 ]' "exit $RC: $ERR"
sed 's/^seed = 1/seed = 1\ncollider_tolerance = 1e-300/' base.toml >tol.toml
run_err run tol.toml --out tol --quiet
check "3 collider_tolerance = 1e-300 (printed without 300 digits)" \
    '[ $RC -ne 0 ] && ! grep -q "0000000000" <<<"$ERR"' "exit $RC: $ERR"

# --- 4. Every file we write is well-formed, every message safe to print ------------
printf 'name = "x"\n"bad\033key\007\000" = 1\n' >ctl.toml
run_err run ctl.toml --out ctl --quiet
check "4 a quoted key holding ESC, BEL (and NUL) bytes" \
    '[ $RC -ne 0 ] && ! grep -q $'"'"'\033'"'"' <<<"$ERR" && ! grep -q $'"'"'\007'"'"' <<<"$ERR"' "exit $RC: $(printf '%q' "$ERR")"
{ echo 'aws_secret_access_key = "AKIAEXAMPLESECRET1234567890"'; cat base.toml; } >secret.toml
run_err run secret.toml --out secret --quiet
check "4 an unknown key holding a secret" \
    '[ $RC -ne 0 ] && ! grep -q AKIAEXAMPLE <<<"$ERR" && grep -q aws_secret_access_key <<<"$ERR"' "exit $RC: $ERR"
sed 's/^name = "cases"/name = "cases"\ndescription = "<\/script><script>alert(1)<\/script>"/' base.toml >xss.toml
run_err run xss.toml --out xss --quiet
run_err replay xss --out xss.html
check "4 replay page with </script> in a run file" \
    '[ $RC -eq 0 ] && ! grep -q "</script><script>alert" xss.html' "exit $RC: ${ERR:-written}"
mkdir -p 'odd&<dir>"' && sed 's/^name = "cases"/name = "odd.name"/' base.toml >'odd&<dir>"/s.toml'
run_err test 'odd&<dir>"' --junit junit.xml
check "4 JUnit report with & < > \" in paths" \
    'python3 -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(\"junit.xml\")"' "exit $RC, junit.xml parses"

# --- 5. Interrupts and long calls ---------------------------------------------------
"$BIN" sweep slowc.toml --out sig --jobs 1 >sig.out 2>sig.err &
PID=$!
sleep 1.5
kill -INT $PID
wait $PID
RC=$?
check "5 sweep receiving SIGINT" \
    '[ $RC -eq 130 ] && grep -qi "left\|continue" sig.err' "exit $RC: $(tail -1 sig.err)"
printf 'scenario = "base.toml"\nreplicates = 2000\n[set]\n"simulation.duration" = 0.01\n[[axis]]\nkey = "controller.p"\nvalues = [0.3]\n' >many.toml
START=$(date +%s.%N)
run_err sweep many.toml --out many --quiet
T2=$(echo "$(date +%s.%N) - $START" | bc)
sed -i 's/replicates = 2000/replicates = 4000/' many.toml
START=$(date +%s.%N)
run_err sweep many.toml --out many4 --quiet
T4=$(echo "$(date +%s.%N) - $START" | bc)
check "5 sweep overhead linear (2,000 vs 4,000 one-step runs)" \
    '[ $RC -eq 0 ] && [ "$(echo "$T4 < 2.6 * $T2" | bc)" = 1 ]' "$(printf '%.2f s / %.2f s' "$T2" "$T4")"

# --- 6. Messages that name the real cause -------------------------------------------
run_err test /dev/zero
check "6 test /dev/zero" '[ $RC -ne 0 ] && ! grep -qi "no such file" <<<"$ERR"' "exit $RC: $ERR"
sed 's/^\[\[robots\]\]/[arena]\nkind = "box"\nmin = [-2e9, -5.0]\nmax = [5.0, 5.0]\n[[robots]]/' base.toml >arena.toml
run_err run arena.toml --out arena --quiet
check "6 too-large arena" '[ $RC -ne 0 ] && grep -q "arena.min\|arena.max" <<<"$ERR"' "exit $RC: $ERR"
sed 's/^\[\[robots\]\]/[arena]\nkind = "box"\nmin = [-5.0, -5.0]\nmax = [5.0, 5.0]\nwall_thickness = 1e300\n[[robots]]/' base.toml >wall.toml
run_err run wall.toml --out wall --quiet
check "6 wall_thickness = 1e300" \
    '[ $RC -ne 0 ] && grep -q "wall_thickness" <<<"$ERR" && ! grep -qi "inside a wall" <<<"$ERR"' "exit $RC: $ERR"
printf '\n[[obstacles]]\nshape = "segment"\nfrom = [3.0, 3.0]\nto = [3.0, 3.000000000000001]\nthickness = 0.1\n' >seg.part
sed '/^\[expect\]/,$d' base.toml >seg.toml && cat seg.part >>seg.toml
run_err run seg.toml --out seg --quiet
check "6 a tiny segment" '[ $RC -ne 0 ] && grep -q "too short" <<<"$ERR"' "exit $RC: $ERR"
printf '\n[[obstacles]]\nshape = "polygon"\nvertices = [[3.0, 3.0], [3.0000000000000001e0, 3.000000000001], [3.000000000001, 3.0]]\n' >tri.part
sed '/^\[expect\]/,$d' base.toml >tri.toml && cat tri.part >>tri.toml
run_err run tri.toml --out tri --quiet
check "6 a tiny triangle" '[ $RC -ne 0 ] && grep -q "too close\|edge" <<<"$ERR"' "exit $RC: $ERR"
LONG=$(printf 'n%.0s' $(seq 1 250))
sed "s/^name = \"cases\"/name = \"$LONG\"/" base.toml >long.toml
mkdir -p longdir && cd longdir || exit 2
ERR=$("$BIN" run ../long.toml --quiet 2>&1)
RC=$?
LEFT=$(find . -name '*.lock' | wc -l)
cd .. || exit 2
check "6 scenario name of 250 bytes" \
    '[ $RC -ne 0 ] && grep -q "name" <<<"$ERR" && [ "$LEFT" -eq 0 ]' "exit $RC, $LEFT lock files left: $ERR"
sed 's/duration = 2.0/duration = 100000.0/' base.toml >pq.toml
timeout -s KILL 0.5 "$BIN" run pq.toml --out pq --format parquet --quiet >/dev/null 2>&1
run_err run pq.toml --out pq --resume --quiet
check "6 --resume on a Parquet run" '[ $RC -ne 0 ] && grep -qi "parquet" <<<"$ERR"' "exit $RC: $ERR"
sed 's/^"collisions.robot_obstacle" = 0/min_gap = { mni = 0.1 }/' base.toml >typo.toml
run_err test typo.toml
check "6 a typo'd condition key {mni = 0.1}" \
    '[ $RC -ne 0 ] && grep -q "did you mean .min." <<<"$ERR$OUT" && ! grep -q "not a key of the summary" <<<"$ERR$OUT"' "exit $RC: $(grep error: <<<"$OUT")"
sed 's/^"collisions.robot_obstacle" = 0/"collisions.robot_obstacle" = 0\nmin_gap = { mni = 0.1 }/' base.toml >bless.toml
cp bless.toml bless.keep
run_err test bless.toml --bless
check "6 --bless with one bad condition" '[ $RC -ne 0 ] && cmp -s bless.toml bless.keep' "exit $RC, file unchanged: $(grep "not blessed" <<<"$OUT")"
run_err test base.toml --jobs 0
check "6 test --jobs 0 (refused like sweep --jobs 0)" '[ $RC -ne 0 ]' "exit $RC: $ERR"
run_err sweep merge camp
cp camp/campaign.json camp/campaign.json.bak
python3 - camp/campaign.json <<'EOF'
import sys
p = sys.argv[1]
t = open(p).read()
open(p, "w").write(t.replace('"', "'", 7))
EOF
run_err sweep merge camp
check "6 a tampered campaign.json" \
    '[ $RC -ne 0 ] && grep -q "campaign.json" <<<"$ERR" && ! grep -qi "field count\|fields, but" <<<"$ERR"' "exit $RC: $ERR"

# --- Python -------------------------------------------------------------------------
if python3 -c "import swarmsim" 2>/dev/null; then
    python3 - "$WORK/base.toml" <<'EOF'
import os, signal, sys, threading, time
import swarmsim
base = sys.argv[1]
def row(case, outcome, ok):
    outcome = " ".join(str(outcome).split()).replace("|", "/")[:150]
    result = ok if isinstance(ok, str) else ("pass" if ok else "FAIL")
    print(f"| {case} | {outcome} | {result} |")
sim = swarmsim.Simulation(base, overrides={"simulation.duration": 100000.0})
threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
t = time.time()
try:
    sim.step(5_000_000)
    row("5 Python step(n) and Ctrl-C", "ran to the end", False)
except KeyboardInterrupt:
    took = time.time() - t
    row("5 Python step(n) and Ctrl-C", f"KeyboardInterrupt after {took:.2f} s at step {sim.steps}", took < 1.0)
status = sim.summary()["status"]
row("5 Python summary status before the duration", status, status == "running")
try:
    import numpy as np
    with_external = open(base).read().replace("[expect]", "[plugins.external]\n[expect]")
    path = os.path.join(os.path.dirname(base), "external.toml")
    open(path, "w").write(with_external)
    ext = swarmsim.Simulation(path)
    forces = np.zeros((len(ext.positions), 2))
    forces[0, 0] = 1e300
    try:
        ext.set_forces(forces)
        row("3 Python set_forces 1e300 N", "accepted", False)
    except ValueError as e:
        row("3 Python set_forces 1e300 N", f"ValueError: {e}", "0000000000" not in str(e))
except ImportError:
    row("3 Python set_forces 1e300 N", "numpy is not installed here", "skipped")
out = os.path.join(os.path.dirname(base), "pyrun")
swarmsim.run(base, out=out)
try:
    swarmsim.run(base, out=out)
    row("6 Python run(out=...) into an existing run", "accepted", False)
except OSError as e:
    row("6 Python run(out=...) into an existing run", f"OSError: {e}",
        "force=True" in str(e) and "--force" not in str(e))
busy = swarmsim.Simulation(base, overrides={"simulation.duration": 100000.0})
errors = []
thread = threading.Thread(target=lambda: busy.step(2_000_000))
thread.start()
while thread.is_alive() and not errors:
    try:
        busy.positions
    except RuntimeError as e:
        errors.append(str(e))
thread.join()
row("6 two threads on one Simulation", errors[0] if errors else "no call overlapped",
    bool(errors) and "Already" not in errors[0])
EOF
    [ $? -eq 0 ] || FAILED=1
else
    for c in "5 Python step(n) and Ctrl-C" "5 Python summary status before the duration" \
        "3 Python set_forces 1e300 N" "6 Python run(out=...) into an existing run" \
        "6 two threads on one Simulation"; do
        row "$c" "the swarmsim Python module is not importable here" skipped
    done
fi
exit $FAILED
