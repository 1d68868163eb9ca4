#!/usr/bin/env bash
# The output (stdout and stderr) and exit status of alphred for a fixed list of 41 command
# lines, 27 of them bad input: for comparing two builds command line by command line,
#   diff <(scripts/cli_output.sh OLD_BINARY) <(scripts/cli_output.sh build/alphred)
# Run from the repository root (the list names scenarios/stand.yaml). The binary's own path is
# printed as BIN, so two builds in different folders compare equal.
set -u
if [[ $# -ne 1 ]]; then echo "usage: $0 ALPHRED_BINARY" >&2; exit 2; fi
B=$1
while IFS= read -r args; do
  echo "### $args"
  eval "$B $args" 2>&1 | sed "s|$B|BIN|g"; echo "rc=${PIPESTATUS[0]}"
done <<'LIST'
--help
help
 
bogus
run --help
run
run --bogus
run scenarios/stand.yaml --out
run scenarios/stand.yaml --out --plots
run scenarios/stand.yaml --step-timeout 0
run scenarios/stand.yaml --step-timeout x
plot --help
plot
view --help
view x.yaml --attach-timeout -1
report --help
serve --help
serve x.yaml --rt-priority 100
serve x.yaml --cpu -1
serve x.yaml --duration 0
teleop --help
teleop
teleop h:1 --connect-timeout -2
sweep --help
sweep x.yaml --executor foo
sweep x.yaml -j 0
sweep x.yaml --jobs 5000
bench --help
bench
bench mpc --help
bench mpc --samples 0
bench mpc --samples 100001
bench mpc --ipopt-every x
bench mpc --repeat 17
bench mpc --callgrind-inputs 3-1
bench mpc --save-qp 12
bench plan --samples 10001
bench sim --bogus
bench perception --help
bench plan --help
bench sim --help
LIST
