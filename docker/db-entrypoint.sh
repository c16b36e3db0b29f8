#!/bin/sh
# PostgreSQL 15 for Roomwise: initdb at first start (trust auth, user $POSTGRES_USER, database
# $POSTGRES_DB), then postgres in the foreground, listening on $PGLISTEN:$PGPORT.
# Trust auth is for tests and single-host set-ups on loopback only; put a password/scram
# pg_hba.conf in $PGDATA for anything else.
set -eu
: "${PGDATA:=/var/lib/postgresql/data}" "${PGPORT:=5432}" "${PGLISTEN:=127.0.0.1}"
: "${POSTGRES_USER:=roomwise}" "${POSTGRES_DB:=roomwise}"
if [ ! -s "$PGDATA/PG_VERSION" ]; then
  echo "db: initdb in $PGDATA"
  mkdir -p "$PGDATA"
  initdb -D "$PGDATA" -U "$POSTGRES_USER" --auth=trust -E UTF8 --locale=C.UTF-8 >/dev/null
  # The database, created over the Unix socket of a short private start.
  pg_ctl -D "$PGDATA" -w -o "-c listen_addresses='' -k /tmp" start >/dev/null
  if [ "$POSTGRES_DB" != postgres ]; then
    createdb -h /tmp -p "$PGPORT" -U "$POSTGRES_USER" "$POSTGRES_DB"
  fi
  pg_ctl -D "$PGDATA" -w -m fast stop >/dev/null
fi
echo "db: postgres on $PGLISTEN:$PGPORT, database $POSTGRES_DB, user $POSTGRES_USER"
exec postgres -D "$PGDATA" -c listen_addresses="$PGLISTEN" -c port="$PGPORT" \
  -c unix_socket_directories=/tmp "$@"
