# What the end-to-end scripts share: a scratch folder that goes at exit together with the
# processes the script started (append their pids to `pids`), failing with those processes'
# logs (the *.out files in the folder), and waiting on a process's output.
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$work"/*.out; do
    if [[ -f "$f" ]]; then echo "--- $f"; cat "$f"; fi
  done >&2
  exit 1
}

# Waits up to 30 s for FILE to contain PATTERN (QEMU's start and the servos' setup take a few
# seconds, several times that while the rest of the suite loads both cores).
wait_for() {
  for _ in $(seq 300); do
    if grep -q "$2" "$1" 2>/dev/null; then return 0; fi
    sleep 0.1
  done
  fail "no '$2' in $1: $(cat "$1" 2>/dev/null)"
}

# Waits for a process's output (FILE) to name its pseudo-terminal after PREFIX.
pty_of() {
  for _ in $(seq 300); do
    local p
    p=$(grep -oP "$2\K/dev/pts/[0-9]+" "$1" 2>/dev/null | head -1 || true)
    if [[ -n "$p" ]]; then echo "$p"; return 0; fi
    sleep 0.1
  done
  fail "no pseudo-terminal in $(cat "$1" 2>/dev/null)"
}
