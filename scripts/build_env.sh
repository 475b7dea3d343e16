# Sourced by the build scripts: how they configure a build tree.
#   ictl_cmake_args   CMake arguments every build shares: ccache as the compiler launcher when it is
#                     installed (ICTL_NO_CCACHE=1 turns it off), so a second build of the same
#                     sources, in this clone or another, is mostly cache hits. A build without it
#                     is the same build, only slower.
#   ictl_elapsed      the time since the script started (bash's SECONDS), for its closing line.
# ccache keys on the preprocessed source and the flags, so a stale hit cannot happen; paths under
# the clone are hashed relative to it (CCACHE_BASEDIR) and the build directory is not hashed
# (CCACHE_NOHASHDIR: only debug info would name it), so another clone of the same commit hits too.
ictl_cmake_args=()
if [[ -z "${ICTL_NO_CCACHE:-}" ]] && command -v ccache >/dev/null; then
  ictl_cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
fi
ictl_elapsed() {
  printf '%dm%02ds' $((SECONDS / 60)) $((SECONDS % 60))
}
