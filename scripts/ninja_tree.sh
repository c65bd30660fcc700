# Sourced by build.sh and sanitize.sh. ninja_tree DIR: makes DIR ready for a Ninja configure.
# A tree an older build.sh configured for Make cannot switch generators in place (CMake refuses),
# so its cache goes; the objects are rebuilt once.
ninja_tree() {
  mkdir -p "$1"
  if [ -f "$1/CMakeCache.txt" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$1/CMakeCache.txt"; then
    rm -rf "$1/CMakeCache.txt" "$1/CMakeFiles"
  fi
}
