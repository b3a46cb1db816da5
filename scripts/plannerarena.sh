#!/usr/bin/env bash
# Serves a benchmark database (ompl_benchmark_statistics' SQLite file) in Planner Arena, the app OMPL users open
# their benchmarks in: Debian 12's ompl-plannerarena (OMPL 1.5.2's R Shiny app), on 127.0.0.1.
#
#   bash scripts/plannerarena.sh results/benchmark.db            then open http://127.0.0.1:8888
#   PORT=9000 bash scripts/plannerarena.sh results/se3_benchmark.db
#   bash scripts/plannerarena.sh --install                      only install it (the README's test command does)
#
# Debian 12's app does not start as packaged: it needs R's pool package, which Debian 12 lacks. So this script
# installs the R packages the app uses (all in Debian), extracts the app from the ompl-plannerarena package into
# build/plannerarena/ (the package itself is not installed: it also pulls in V8 and Node.js, which the app does not
# use), replaces dbPool(...) by DBI::dbConnect(...) there, as later OMPL versions do, and serves DB as the app's
# default database. The system's files are not touched. Runs as root (apt-get) when something is missing.
set -euo pipefail
usage="usage: bash scripts/plannerarena.sh DB | --install"
[ $# = 1 ] || { echo "$usage" >&2; exit 2; }
if [ "$1" != --install ]; then
  [ -f "$1" ] || { echo "plannerarena: $1: no such file" >&2; exit 2; }
  db=$(realpath "$1")
fi
cd "$(dirname "$0")/.."
port=${PORT:-8888}
# What the app needs (python3-websocket and Chromium for tests/report/test_plannerarena.py, which drives it).
bash scripts/install-deps.sh r-base-core r-cran-shiny r-cran-shinyjs r-cran-dplyr r-cran-dbplyr r-cran-tidyr \
  r-cran-ggplot2 r-cran-hmisc r-cran-rsqlite r-cran-markdown r-cran-dbi chromium python3-websocket

app=build/plannerarena/app
if [ ! -f "$app/server.R" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  # apt-get download needs the package lists, which a fresh image may not have yet.
  (cd "$work" && { apt-get download ompl-plannerarena > /dev/null 2>&1 || { apt-get update > /dev/null &&
    apt-get download ompl-plannerarena; }; })
  dpkg-deb -x "$work"/ompl-plannerarena_*.deb "$work/root"
  mkdir -p "$(dirname "$app")"
  rm -rf "$app"
  cp -r "$work/root/usr/share/ompl/plannerarena" "$app"
  # The one change: a plain DBI connection instead of pool's (Debian 12 has no r-cran-pool).
  sed -i -e 's/^library(pool)$/library(DBI)/' -e 's/dbPool(RSQLite::SQLite(), /DBI::dbConnect(RSQLite::SQLite(), /' \
    "$app/server.R"
  grep -q 'DBI::dbConnect(RSQLite::SQLite(), ' "$app/server.R" && ! grep -q 'pool' "$app/server.R" || {
    echo "plannerarena: the app in ompl-plannerarena is not the one this script knows how to patch" >&2
    exit 1
  }
fi
[ "$1" = --install ] && exit 0
cp "$db" "$app/www/benchmark.db"
echo "plannerarena: serving $db on http://127.0.0.1:$port (Ctrl-C stops it)"
exec Rscript -e "shiny::runApp('$app', host = '127.0.0.1', port = $port, launch.browser = FALSE)"
