# Sourced by the tests that build projects against an installed gig
# (projects_setup.sh, and templates_test.sh and out_of_tree_test.sh, which
# read what it made): gig installed into a prefix, and a project configured
# and built against it the way a user would, with the compiler, compiler
# launcher and sanitizer flags of the gig build under test.
#
# Set before sourcing: build (gig's build dir), and optionally cxx, launcher,
# sanitize (a ;-list of flags, from a GIG_SANITIZE build: a project linking
# that libgig is built with the same runtime).
sanitize=${sanitize:-}
sanitize=${sanitize//;/ }
step() { echo "== $*"; }

# projects_folder BUILD: where projects_setup.sh installs gig and builds the projects.
projects_folder() { echo "$1/tests/install/projects"; }

# template_kinds: the kinds `gig new` has templates of, as the installed gig
# ($gig) says ("gig new attacker|concept|... NAME [DIR]"), so that a new kind
# is built and tested without being named here.
template_kinds() {
  local kinds
  kinds=$("$gig" new --help | sed -n 's/^gig new \([a-z|]*\) NAME .*/\1/p' | tr '|' ' ')
  [ -n "$kinds" ] || { echo "gig new --help names no kinds" >&2; return 1; }
  echo "$kinds"
}

# install_gig PREFIX: cmake --install of gig's build into PREFIX.
install_gig() {
  cmake --install "$build" --prefix "$1" > "$1.install.log"
  echo "installed $(wc -l < "$1.install.log") files ($SECONDS s)"
}

# configure_project SOURCE BUILD PREFIX [cmake args...]: configured quietly
# (the log printed on failure). Unoptimised: compiling is most of these
# tests' time (-O0 compiles about 20% faster than Release here), and what
# they run is small.
configure_project() {
  local source=$1 binary=$2 prefix=$3
  shift 3
  local args=(-S "$source" -B "$binary" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O0 $sanitize"
              -DCMAKE_PREFIX_PATH="$prefix" "$@")
  [ -n "$sanitize" ] && args+=(-DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize"
                               -DCMAKE_MODULE_LINKER_FLAGS="$sanitize")
  [ -n "${cxx:-}" ] && args+=(-DCMAKE_CXX_COMPILER="$cxx")
  [ -n "${launcher:-}" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
  cmake "${args[@]}" > "$binary.configure.log" 2>&1 || { cat "$binary.configure.log"; return 1; }
}

# build_project BUILD [cmake --build args...]: its log in BUILD.build.log,
# printed on failure.
build_project() {
  local binary=$1
  shift
  cmake --build "$binary" -j 2 "$@" > "$binary.build.log" 2>&1 || { cat "$binary.build.log"; return 1; }
}
