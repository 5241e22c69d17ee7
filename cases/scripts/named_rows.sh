# Shared by the case scripts that write one CSV row per NAME=FILE argument (vg_table.sh,
# lattice-young-laplace/critical_suction.sh). Source it, then
#   named_rows OUT HEADER ROW NAME=FILE [NAME=FILE ...]
# writes the line HEADER and, for each argument, what the shell function `ROW NAME FILE` prints, into
# OUT.tmp, and renames that to OUT once every row is written; when ROW fails, OUT is left as it was and
# named_rows returns its status.
named_rows() {
  named_rows_out=$1
  named_rows_row=$3
  echo "$2" > "$named_rows_out.tmp"
  shift 3
  for named_rows_arg in "$@"; do
    "$named_rows_row" "${named_rows_arg%%=*}" "${named_rows_arg#*=}" >> "$named_rows_out.tmp" || {
      named_rows_status=$?
      rm -f "$named_rows_out.tmp"
      return "$named_rows_status"
    }
  done
  mv "$named_rows_out.tmp" "$named_rows_out"
}
