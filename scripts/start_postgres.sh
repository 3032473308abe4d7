#!/usr/bin/env bash
# Start a throwaway PostgreSQL server on loopback for the study tests (installs Debian's postgresql
# package if it is missing) and print its SQLAlchemy URL. Stop it with:
#   su postgres -c "$(ls -d /usr/lib/postgresql/*/bin | sort -V | tail -1)/pg_ctl -D ${PGDATA_DIR:-/tmp/swimmer-pg} stop"
set -euo pipefail
if ! ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1; then
  apt-get update -qq >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq postgresql >/dev/null
fi
BIN=$(ls -d /usr/lib/postgresql/*/bin | sort -V | tail -1)
DATA=${PGDATA_DIR:-/tmp/swimmer-pg}
PORT=${PGPORT:-55432}
if [ -f "$DATA/postmaster.pid" ]; then
  su postgres -c "$BIN/pg_ctl -D $DATA stop -m fast" >/dev/null 2>&1 || true
fi
rm -rf "$DATA"
mkdir -p "$DATA"
chown postgres "$DATA"
su postgres -c "$BIN/initdb -D $DATA -A trust -U postgres" >/dev/null
su postgres -c "$BIN/pg_ctl -D $DATA -o '-p $PORT -k /tmp -c listen_addresses=127.0.0.1' -l $DATA/server.log -w start" >/dev/null
su postgres -c "$BIN/psql -h 127.0.0.1 -p $PORT -U postgres -q -c 'CREATE DATABASE swimmer_test'" >/dev/null
echo "postgresql://postgres@127.0.0.1:$PORT/swimmer_test"
