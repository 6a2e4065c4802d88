# shellcheck shell=bash
# Sourced by the scripts/plot_* scripts, before they change to the repository root: what each
# needs before it draws a chart with gnuplot.
plot_caller_dir=$PWD

# PATH as the caller named it, made absolute (read from where the script was called).
plot_absolute() {
  case "$1" in
    /*) printf '%s\n' "$1" ;;
    *) printf '%s\n' "$plot_caller_dir/$1" ;;
  esac
}

# Installs gnuplot (Debian gnuplot-nox) when it is missing.
plot_need_gnuplot() {
  command -v gnuplot > /dev/null && return 0
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends gnuplot-nox
}

# Prints the CLI the data come through: $SHELTER as the caller named it, else the repository's
# build/cli/shelter; fails when it is not built. Call from the repository root.
plot_shelter() {
  local bin=build/cli/shelter
  [ -z "${SHELTER:-}" ] || bin=$(plot_absolute "$SHELTER")
  if [ ! -x "$bin" ]; then
    echo "error: $bin not built (cmake --build build --target shelter)" >&2
    return 1
  fi
  printf '%s\n' "$bin"
}
