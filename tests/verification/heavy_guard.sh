# heavy_guard.sh TIER COMMAND...: runs a full- or study-tier case's ctest step only when asked for
# (WETDEM_HEAVY_TESTS=1, set by `ctest --preset full`); otherwise exit 77, which ctest reports as skipped.
tier=$1
shift
if [ "${WETDEM_HEAVY_TESTS:-0}" != 1 ]; then
  echo "skipped: a $tier-tier case (minutes to hours of CPU); run it with ctest --preset full -L heavy," \
    "WETDEM_HEAVY_TESTS=1, or wetdem verify --tier $tier"
  exit 77
fi
exec "$@"
