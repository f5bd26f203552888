# Shared by the command-line tests: a scratch directory, and named checks that are counted.
# Source it, run `check NAME COMMAND...` for each check, and end with `finish`.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1"; }
check() { local name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
# Prints the exit code of a command (its stdout dropped, its stderr kept in $work/stderr).
exit_code() { set +e; "$@" >/dev/null 2>"$work/stderr"; local code=$?; set -e; echo $code; }
# True when no file matches any of the glob patterns (compgen -G fails when its pattern matches
# nothing; `! ls A* B*` also passed when only one of the globs was empty).
none_match() { local pattern; for pattern; do if compgen -G "$pattern" > /dev/null; then return 1; fi; done; }
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; }
