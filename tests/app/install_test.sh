#!/bin/sh
# `cmake --install` puts alphred and its robots where the installed binary finds them: a
# two-line scenario in a folder of its own, run from /, drives the default robot (alphred2)
# from <prefix>/share/alphred/robots. Usage: install_test.sh BUILD_DIR [CMAKE]
set -eu
build=$1
cmake=${2:-cmake}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/alphred_install_test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$cmake" --install "$build" --prefix "$tmp/prefix" >/dev/null
test -x "$tmp/prefix/bin/alphred"
test -f "$tmp/prefix/share/alphred/robots/alphred2/robot.yaml"
test -f "$tmp/prefix/share/alphred/robots/alphred2/alphred2.xml"
mkdir "$tmp/some_folder"
printf 'name: x\nduration_s: 1\n' > "$tmp/some_folder/s.yaml"
cd /
"$tmp/prefix/bin/alphred" run "$tmp/some_folder/s.yaml" --out "$tmp/out" --quiet
grep -q '"robot": *"alphred2"' "$tmp/out/summary.json" || { echo "summary.json names no alphred2:"; cat "$tmp/out/summary.json"; exit 1; }
# The robot came from the installed copy: without it the same run cannot find a robot.
mv "$tmp/prefix/share/alphred/robots" "$tmp/prefix/share/alphred/robots_moved"
if "$tmp/prefix/bin/alphred" run "$tmp/some_folder/s.yaml" --out "$tmp/out2" --quiet 2>"$tmp/err"; then
  echo "ran without the installed robots"; exit 1
fi
grep -q "unknown robot 'alphred2'" "$tmp/err" || { echo "unexpected error:"; cat "$tmp/err"; exit 1; }
echo "installed alphred ran s.yaml from / on alphred2"
