#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every C++ file follows .clang-format (applied once to all of them): a change that does
# not is named here with the first lines clang-format would change. Fix with
#   clang-format -i FILE...
#
#   tests/packaging/test_source_format.sh SOURCE_DIR
set -euo pipefail
source_dir="$1"
cd "$source_dir"
command -v clang-format >/dev/null || { echo "FAIL: clang-format is not installed (packaging/setup.sh installs it)"; exit 1; }
mapfile -t files < <(find core ui app bindings tests resources docs -name '*.cpp' -o -name '*.h' | sort)
[ "${#files[@]}" -gt 100 ] || { echo "FAIL: only ${#files[@]} C++ files found in $source_dir"; exit 1; }
bad=()
for f in "${files[@]}"; do
    clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ "${#bad[@]}" -gt 0 ]; then
    echo "FAIL: ${#bad[@]} of ${#files[@]} files do not follow .clang-format:"
    for f in "${bad[@]:0:20}"; do
        echo "  $f"
        clang-format "$f" | diff "$f" - | head -6 | sed 's/^/      /'
    done
    exit 1
fi
echo "${#files[@]} C++ files follow .clang-format ($(clang-format --version | head -1))"
