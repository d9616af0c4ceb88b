# Sourced by the end-to-end tests (lib.sh, reproduce.sh).
# wait_for SECONDS COMMAND...: polls the command every 0.1 s; false on timeout.
wait_for() {
  local until=$(( $(date +%s%N) + $1 * 1000000000 )); shift
  while (( $(date +%s%N) < until )); do "$@" && return 0; sleep 0.1; done
  return 1
}
