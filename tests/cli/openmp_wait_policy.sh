#!/bin/sh
# wetdem runs OpenMP with a passive wait policy unless the user set one (issue #20 item 6): a plain `wetdem`
# command (cli/openmp_wait_policy.hpp) and `import wetdem` (python/wetdem/__init__.py). The runtime's own report
# of its settings (OMP_DISPLAY_ENV=verbose, printed when it initialises: libgomp at load, LLVM's libomp at the
# first parallel region, hence a scene run) shows what took effect: libgomp prints GOMP_SPINCOUNT (0 when
# passive, 300000 by default), libomp KMP_BLOCKTIME (0 when passive, 200 ms by default). A re-executed process
# reports twice: the last report is the one of the process that ran the command.
# Usage: openmp_wait_policy.sh cli WETDEM SCENE WORKDIR
#        openmp_wait_policy.sh python PYTHON SCENE WORKDIR   (PYTHONPATH: the build's python folder)
set -eu
kind=$1 exe=$2 scene=$3 work=$4
mkdir -p "$work"

case "$kind" in
  cli | python) ;;
  *) echo "openmp_wait_policy.sh: unknown kind '$kind' (cli or python)" >&2; exit 2 ;;
esac

settings() { # $@: env assignments; prints the runtime's last report of each setting
  case "$kind" in
    cli) set -- "$@" "$exe" run "$scene" --out "$work/out" --quiet ;;
    python) set -- "$@" "$exe" -c "import sys, wetdem; wetdem.run_scene(sys.argv[1])" "$scene" ;;
  esac
  env -u OMP_WAIT_POLICY OMP_NUM_THREADS=2 OMP_DISPLAY_ENV=verbose "$@" 2>&1 >/dev/null |
    grep -E "OMP_WAIT_POLICY|GOMP_SPINCOUNT|KMP_BLOCKTIME" |
    sed -e "s/^ *//" -e "s/ *= */=/" | awk -F= '{last[$1] = $2} END {for (k in last) print k "=" last[k]}'
}
fail=0
check() { # $1 = label, $2 = settings, $3 = regex that must match a line
  if printf '%s\n' "$2" | grep -Eq "$3"; then echo "ok: $1"; else echo "FAIL: $1: no line matches $3 in:"; printf '%s\n' "$2"; fail=1; fi
}

unset_policy=$(settings)
[ -n "$unset_policy" ] || { echo "FAIL: the OpenMP runtime printed no settings (OMP_DISPLAY_ENV)"; exit 1; }
check "unset: passive" "$unset_policy" "OMP_WAIT_POLICY='?PASSIVE"
if printf '%s\n' "$unset_policy" | grep -q GOMP_SPINCOUNT; then
  check "unset: libgomp does not spin" "$unset_policy" "GOMP_SPINCOUNT='?0'?$"
else
  check "unset: libomp does not spin" "$unset_policy" "KMP_BLOCKTIME='?0"
fi
active=$(settings OMP_WAIT_POLICY=ACTIVE)
check "user's ACTIVE kept" "$active" "OMP_WAIT_POLICY='?ACTIVE"
exit $fail
