#!/bin/sh
# Writes the gzipped man page of a built program from its own --help and
# --version (help2man), so the page cannot drift from the program.
#
#   man-page.sh OUT.1.gz PROGRAM "ONE-LINE DESCRIPTION" [SUBCOMMANDS]
#
# With SUBCOMMANDS set to "subcommands", the help of every subcommand is added
# as a SUBCOMMANDS section (cli-subcommands-man.pl). Called by the build
# (cmake/IntentscopePackaging.cmake, intentscope_add_man_page).
set -eu
out=$1 program=$2 description=$3 subcommands=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
name=$(basename "$program")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# English whatever the builder's locale or the language chosen in the
# builder's own settings (the GUI translates its help by both), hence empty
# XDG folders; the GUI needs a platform plugin to start, and a headless
# builder has no display. In a sanitizer build the leak check at exit is the
# tests' business, not a reason to fail the man page.
LC_ALL=C.UTF-8 QT_QPA_PLATFORM=offscreen
XDG_CONFIG_HOME=$work/config XDG_DATA_HOME=$work/data XDG_CACHE_HOME=$work/cache
ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0
export LC_ALL QT_QPA_PLATFORM XDG_CONFIG_HOME XDG_DATA_HOME XDG_CACHE_HOME ASAN_OPTIONS
unset LANGUAGE LANG

case $name in
  intentscope) other='intentscope\-cli' ;;
  *) other=intentscope ;;
esac
printf '[SEE ALSO]\n.BR %s (1)\n' "$other" > "$work/see-also.h2m"
includes="--include=$work/see-also.h2m"
if [ "$subcommands" = subcommands ]; then
  "$here/cli-subcommands-man.pl" "$program" "$name" > "$work/subcommands.h2m"
  includes="$includes --include=$work/subcommands.h2m"
fi

# Run through PATH so that argv[0], which the usage lines print, is the bare
# name and not the build directory.
# shellcheck disable=SC2086 # $includes is a list of options
PATH="$(dirname "$program"):$PATH" help2man --no-info --section=1 --name="$description" \
  $includes --output="$work/$name.1" "$name"
gzip -9n < "$work/$name.1" > "$out.tmp"
mv "$out.tmp" "$out"
