# Shared by the shell tests that build a fixture root (tests/faults, tests/slurm): writes the case.toml of a
# fixture case with one comparison, result r.csv against REFERENCE, rows by key k, one column v.
# usage: fixture_case FILE SHOWS LABEL RUN REFERENCE GATE COLUMN_TOLERANCES [LINE ...]
#   RUN is the TOML array of run commands, COLUMN_TOLERANCES what follows `name = "v", ` in the column's
#   inline table (e.g. 'rel = 0, abs = 0.1'); each LINE is written as it is, after `label` and before `run`
#   (e.g. 'timeout_s = 1'). Values are written as given: quote TOML strings inside RUN yourself.
fixture_case() {
  local file=$1 shows=$2 label=$3 run=$4 reference=$5 gate=$6 column=$7
  shift 7
  {
    printf 'shows = "%s"\ntier = "fast"\nlabel = "%s"\n' "$shows" "$label"
    local line
    for line in "$@"; do
      printf '%s\n' "$line"
    done
    printf 'run = %s\n\n[[compare]]\nresult = "r.csv"\nreference = "%s"\nkey = "k"\ngate = %s\n' \
      "$run" "$reference" "$gate"
    printf 'columns = [{ name = "v", %s }]\n' "$column"
  } > "$file"
}
