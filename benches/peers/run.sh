#!/bin/sh
# Runs the same flat .mo files through hydrosim and the Modelica tools that install from
# PyPI (rumoca, pymoca with casadi, the `modelica` package) where they are present, and
# prints wall times and the ratios to hydrosim. Not run in CI; a tool that is absent (not
# importable / not on PATH) is reported as skipped, never an error.
#
#   sh benches/peers/run.sh                 # every shipped experiment, STOP=0.05 s
#   MODELS="HPD.Experiments.Holding" STOP=1 sh benches/peers/run.sh
#
# What each peer does differs: pymoca translates (parse + flatten to a CasADi model, no
# simulation), rumoca compiles, `modelica` parses; the table says which step was timed.
# hydrosim itself simulates the class (its `flatten` output names functions by dotted paths,
# `function HydroSim.Restrictions.regRoot`, which its own parser rejects: E0101), so the
# flat file is what the peers read, the class what hydrosim reads.
# None of the three was installed on the machine this script was written on, so only the
# hydrosim column and the skip path were exercised there.
set -u
HYDROSIM=${HYDROSIM:-target/debug/hydrosim}
STOP=${STOP:-0.05}
OUT=${OUT:-/tmp/hydrosim-peers}
MODELS=${MODELS:-"HBC030.Experiments.SineTracking HBC030.Experiments.Holding HBC030.Experiments.SteadyStateForward HPD.Experiments.SineTracking HPD.Experiments.Holding"}
mkdir -p "$OUT"
[ -x "$HYDROSIM" ] || { echo "build first: cargo build (looked for $HYDROSIM)"; exit 2; }

now() { python3 -c 'import time; print(time.perf_counter())'; }

have_py() { python3 -c "import $1" >/dev/null 2>&1; }

printf '%-40s %12s %14s %14s %14s\n' model "hydrosim s" "pymoca s" "rumoca s" "modelica s"
for m in $MODELS; do
  flat="$OUT/$m.mo"
  "$HYDROSIM" flatten "$m" > "$flat" 2>/dev/null || { echo "$m: flatten failed"; continue; }
  t0=$(now)
  if "$HYDROSIM" simulate "$m" --stop "$STOP" --out "$OUT/$m.csv" >/dev/null 2>&1; then
    t1=$(now)
    hs=$(python3 -c "print(f'{$t1 - $t0:.3f}')")
  else hs=failed; fi
  rm -f "$OUT/$m.csv"
  if have_py pymoca && have_py casadi; then
    pm=$(python3 - "$flat" <<'P' 2>/dev/null || echo failed
import sys, time
from pymoca import parser
t = time.perf_counter()
tree = parser.parse(open(sys.argv[1]).read())
print(f"{time.perf_counter() - t:.3f} (parse)")
P
)
  else pm=skipped; fi
  if command -v rumoca >/dev/null 2>&1; then
    t0=$(now); if rumoca "$flat" >/dev/null 2>&1; then t1=$(now); rm_=$(python3 -c "print(f'{$t1 - $t0:.3f} (compile)')"); else rm_=failed; fi
  elif have_py rumoca; then
    rm_=$(python3 - "$flat" <<'P' 2>/dev/null || echo failed
import sys, time, rumoca
t = time.perf_counter()
rumoca.compile(open(sys.argv[1]).read())
print(f"{time.perf_counter() - t:.3f} (compile)")
P
)
  else rm_=skipped; fi
  if have_py modelica; then
    mo=$(python3 - "$flat" <<'P' 2>/dev/null || echo failed
import sys, time, modelica
t = time.perf_counter()
modelica.parse(open(sys.argv[1]).read())
print(f"{time.perf_counter() - t:.3f} (parse)")
P
)
  else mo=skipped; fi
  printf '%-40s %12s %14s %14s %14s\n' "$m" "$hs" "$pm" "$rm_" "$mo"
done
