# Every C++ source follows .clang-format (Google style, 100 columns): lists each file that does
# not, with the first lines clang-format would change. Fix with:
#   clang-format -i $(find bench learner nodes policy sim tests -name '*.cc' -o -name '*.h' -o -name '*.cpp')
set -uo pipefail
SRC="$2"
cd "$SRC" || exit 1
command -v clang-format > /dev/null || { echo "FAIL: clang-format not installed (./launch_scripts/setup.sh installs it)"; exit 1; }
bad=0 n=0
while IFS= read -r f; do
  n=$((n + 1))
  if ! clang-format --dry-run -Werror "$f" > /dev/null 2>&1; then
    echo "FAIL: $f is not formatted:"
    clang-format "$f" | diff "$f" - | head -8
    bad=$((bad + 1))
  fi
done < <(find bench learner nodes policy sim tests -name '*.cc' -o -name '*.h' -o -name '*.cpp' | sort)
echo "$n files checked, $bad not formatted"
test "$n" -gt 100 -a "$bad" = 0
