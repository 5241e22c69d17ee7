# Shared by the fault scripts: bash <script>.sh WETDEM FAULT_TOOL WORKDIR SOURCEDIR
set -u
W=$1
TOOL=$2
WORK=$3
SRC=$4
SCENES=$SRC/scenes
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK" || exit 1
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
pass() { echo "ok: $*"; }

# expect RC REGEX -- command...: runs it, checks the exit code and that stderr+stdout match REGEX.
expect() {
  local rc=$1 regex=$2
  shift 3
  local out got
  out=$("$@" 2>&1)
  got=$?
  if [[ $got -ne $rc ]]; then
    fail "$* -> exit $got, expected $rc; output: ${out:0:400}"
  elif ! grep -Eq -- "$regex" <<<"$out"; then
    fail "$* -> message does not match '$regex': ${out:0:400}"
  else
    pass "$* -> exit $rc, '$regex'"
  fi
}

# snapshot_sums DIR: the sha256 of every file in DIR (to prove earlier good files untouched).
# Temporaries (*.tmp.<pid>) are left out: a killed run's are removed by the next writer, by design.
sums() { (cd "$1" && find . -type f ! -name '*.tmp.*' -print0 | sort -z | xargs -0 -r sha256sum); }

same_files() { # same_files BEFORE_SUMS DIR WHAT
  if [[ "$1" == "$(sums "$2")" ]]; then pass "$3: earlier files unchanged"; else fail "$3: earlier files changed"; fi
}

no_temporaries() { # no_temporaries DIR WHAT
  local left
  left=$(find "$1" -name '*.tmp.*' | head -3)
  if [[ -z "$left" ]]; then pass "$2: no temporary left"; else fail "$2: temporaries left: $left"; fi
}

finish() {
  if [[ $failures -gt 0 ]]; then
    echo "$failures failure(s)"
    exit 1
  fi
  echo "all passed"
  exit 0
}
