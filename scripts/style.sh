#!/usr/bin/env bash
# The style that a tool keeps (CI runs `scripts/style.sh --check`):
#   - every C++ source is formatted by clang-format with .clang-format (Debian 12's clang-format 14);
#   - no function in app/ core/ render/ ui/ is longer than 120 lines (counted by universal-ctags).
# Without --check it formats the tree in place and lists the long functions.
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
[ "${1:-}" = "--check" ] && check=1
for tool in clang-format ctags; do
  command -v "$tool" > /dev/null || { echo "style: $tool is missing (scripts/setup.sh installs it)" >&2; exit 2; }
done
mapfile -t sources < <(git ls-files '*.cpp' '*.hpp' '*.h')
status=0
if [ $check = 1 ]; then
  unformatted=()
  for f in "${sources[@]}"; do
    clang-format --style=file "$f" | cmp -s - "$f" || unformatted+=("$f")
  done
  if [ ${#unformatted[@]} -gt 0 ]; then
    echo "style: ${#unformatted[@]} file(s) differ from .clang-format (run scripts/style.sh to format them):" >&2
    printf '  %s\n' "${unformatted[@]}" >&2
    status=1
  fi
else
  clang-format --style=file -i "${sources[@]}"
fi
limit=120
long=$(ctags -R --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat="%{end} %{line} %{input} %{name}" \
         app core render ui 2> /dev/null |
       awk -v L=$limit '$1 != "" && $1 - $2 + 1 > L { printf "  %s:%d %s (%d lines)\n", $3, $2, $4, $1 - $2 + 1 }')
if [ -n "$long" ]; then
  echo "style: functions longer than $limit lines:" >&2
  echo "$long" >&2
  status=1
fi
[ $status = 0 ] && echo "style: ${#sources[@]} sources formatted, no function over $limit lines" >&2
exit $status
