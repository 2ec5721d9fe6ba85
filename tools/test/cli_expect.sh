# Shared by the CLI tests (sourced): fail and expect_2.
#   fail MESSAGE...            prints FAIL: MESSAGE and exits 1
#   expect_2 NAME PATTERN CMD  runs CMD, requires exit status 2 and PATTERN in its stderr
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_2() {
  local name="$1" pattern="$2"; shift 2
  local rc=0
  "$@" > "$TEST_TMPDIR/$name.out" 2> "$TEST_TMPDIR/$name.err" || rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2"
  grep -q -- "$pattern" "$TEST_TMPDIR/$name.err" || fail "$name: message lacks '$pattern': $(cat "$TEST_TMPDIR/$name.err")"
}
