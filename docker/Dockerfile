# Roomwise container images: one multi-target Dockerfile, so the project compiles once.
#
#   build      debian:bookworm-slim + the -dev packages of scripts/install-deps; compiles
#              server, simulator and agent (no tests, no benchmarks)
#   server     roomwise-server + migrations/ + the shipped office building
#   simulator  roomwise-sim + the door schedule
#   agent      roomwise-agent
#   vda5050    roomwise-vda5050, the VDA 5050 bridge (and roomwise-vda5050-vehicle, the simulated
#              vehicle), docs/vda5050.md
#   db         Debian's postgresql-15 (initdb at first start, see docker/db-entrypoint.sh)
#
# The build context is the repository root (ignore list: docker/Dockerfile.dockerignore):
#   docker build -f docker/Dockerfile --target server -t roomwise/server .
#   podman build -f docker/Dockerfile --ignorefile docker/Dockerfile.dockerignore --target server ...
# BUILD_JOBS limits the compile's parallelism (default: all cores of the builder).

ARG DEBIAN_IMAGE=docker.io/library/debian:bookworm-slim

# ---------------------------------------------------------------------------------------------
FROM ${DEBIAN_IMAGE} AS build
ENV DEBIAN_FRONTEND=noninteractive
# Only the dependency list first: this layer (the slow apt install) survives source changes.
# chromium is needed only by the browser test (not built here), so it is dropped from the list.
COPY scripts/install-deps /tmp/install-deps
RUN sed -i '/^ *chromium *$/d' /tmp/install-deps \
 && /tmp/install-deps \
 && rm -rf /var/lib/apt/lists/* /tmp/install-deps
WORKDIR /src
COPY CMakeLists.txt ./
COPY proto proto
COPY server server
COPY robot_agent robot_agent
COPY simulator simulator
COPY vda5050_bridge vda5050_bridge
COPY tools tools
COPY migrations migrations
ARG BUILD_JOBS=
# Without web/ in the context the dashboard is not built (it needs the npm registry anyway).
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DROOMWISE_BUILD_TESTS=OFF -DROOMWISE_BUILD_BENCH=OFF -DCMAKE_CXX_COMPILER_LAUNCHER= \
 && cmake --build /build ${BUILD_JOBS:+-j ${BUILD_JOBS}} \
      --target roomwise_server roomwise_sim roomwise_agent roomwise_vda5050_bridge roomwise_vda5050_vehicle \
 && mkdir -p /out \
 && cp /build/server/app/roomwise-server /build/simulator/roomwise-sim \
       /build/robot_agent/roomwise-agent /build/vda5050_bridge/roomwise-vda5050 \
       /build/vda5050_bridge/roomwise-vda5050-vehicle /out/ \
 && strip --strip-debug /out/*

# ---------------------------------------------------------------------------------------------
# What all three programs link against (Debian's runtime packages, from ldd + dpkg -S).
FROM ${DEBIAN_IMAGE} AS runtime
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libabsl20220623 libspdlog1.10 libfmt9 libyaml-cpp0.7 ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --create-home --home-dir /var/lib/roomwise roomwise
WORKDIR /opt/roomwise

# ---------------------------------------------------------------------------------------------
FROM runtime AS server
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libompl16 libpq5 libcpp-httplib0.11 libboost-filesystem1.74.0 \
      libboost-serialization1.74.0 libode8 \
 && rm -rf /var/lib/apt/lists/*
COPY migrations /opt/roomwise/migrations
COPY simulator/worlds/office /opt/roomwise/worlds/office
COPY --from=build /out/roomwise-server /usr/local/bin/roomwise-server
ENV ROOMWISE_MIGRATIONS_DIR=/opt/roomwise/migrations \
    ROOMWISE_BUILDING=/opt/roomwise/worlds/office/building.yaml \
    ROOMWISE_DATA_DIR=/var/lib/roomwise \
    ROOMWISE_GRPC_LISTEN=0.0.0.0:50051 \
    ROOMWISE_HTTP_LISTEN=0.0.0.0:8080
USER roomwise
EXPOSE 50051 8080
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/roomwise-server"]

# ---------------------------------------------------------------------------------------------
FROM runtime AS simulator
COPY simulator/worlds/office/door_schedule.yaml /opt/roomwise/door_schedule.yaml
COPY --from=build /out/roomwise-sim /usr/local/bin/roomwise-sim
ENV ROOMWISE_SCHEDULE=/opt/roomwise/door_schedule.yaml \
    ROOMWISE_LISTEN=0.0.0.0:50061
USER roomwise
EXPOSE 50061
ENTRYPOINT ["/usr/local/bin/roomwise-sim"]

# ---------------------------------------------------------------------------------------------
FROM runtime AS agent
COPY docker/agent-entrypoint.sh /usr/local/bin/agent-entrypoint.sh
COPY --from=build /out/roomwise-agent /usr/local/bin/roomwise-agent
USER roomwise
ENTRYPOINT ["/usr/local/bin/agent-entrypoint.sh"]

# ---------------------------------------------------------------------------------------------
# The VDA 5050 bridge; configure it with ROOMWISE_SERVER, ROOMWISE_BROKER_HOST, ..._PORT,
# ROOMWISE_MANUFACTURER, ROOMWISE_SERIAL_NUMBERS (and ROOMWISE_BROKER_PASSWORD etc.).
FROM runtime AS vda5050
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends libpaho-mqttpp3-1 libpaho-mqtt1.3 libcpp-httplib0.11 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /out/roomwise-vda5050 /usr/local/bin/roomwise-vda5050
COPY --from=build /out/roomwise-vda5050-vehicle /usr/local/bin/roomwise-vda5050-vehicle
ENV ROOMWISE_METRICS_LISTEN=0.0.0.0:9105
USER roomwise
EXPOSE 9105
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/roomwise-vda5050"]

# ---------------------------------------------------------------------------------------------
# PostgreSQL 15 from Debian; no project code, so it does not wait for the build stage.
FROM ${DEBIAN_IMAGE} AS db
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends postgresql-15 \
 && rm -rf /var/lib/apt/lists/* \
 && install -d -o postgres -g postgres -m 700 /var/lib/postgresql/data
COPY docker/db-entrypoint.sh /usr/local/bin/db-entrypoint.sh
ENV PGDATA=/var/lib/postgresql/data \
    PGPORT=5432 \
    PGLISTEN=127.0.0.1 \
    POSTGRES_USER=roomwise \
    POSTGRES_DB=roomwise \
    PATH=/usr/lib/postgresql/15/bin:$PATH
USER postgres
EXPOSE 5432
STOPSIGNAL SIGINT
HEALTHCHECK --interval=2s --timeout=3s --retries=30 \
  CMD pg_isready -h "$PGLISTEN" -p "$PGPORT" -U "$POSTGRES_USER" -d "$POSTGRES_DB" -q
ENTRYPOINT ["/usr/local/bin/db-entrypoint.sh"]
