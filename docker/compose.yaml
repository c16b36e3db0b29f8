# Roomwise fleet in containers: PostgreSQL, server, simulator and N robot agents.
#
#   docker compose -f docker/compose.yaml up -d --scale agent=4        (Docker Compose v2)
#   docker-compose -f docker/compose.yaml up -d --scale agent=4        (1.29, also against Podman)
#
# Every service uses the host's network (`network_mode: host`) and listens on 127.0.0.1 only,
# so nothing is reachable from outside the machine; the ports are set by the variables below
# (shell environment or docker/.env). Images: built by `build:` (Docker) or beforehand with
# docker/test.sh / the `podman build` commands in README.md ("Running in containers").
#
#   ROOMWISE_DB_PORT     5432    PostgreSQL (trust auth on loopback)
#   ROOMWISE_GRPC_PORT   50051   server gRPC (agents, simulator, grpcurl)
#   ROOMWISE_HTTP_PORT   8080    REST API at /v1/...
#   ROOMWISE_SIM_PORT    50061   simulator (doors and charging stations)
#   ROOMWISE_SPEED       60      simulated seconds per wall second
#   ROOMWISE_WORKLOAD_RATE 0     execute tasks the simulator submits per simulated hour
#   ROOMWISE_TAG         latest  image tag

x-build: &build
  context: ..
  dockerfile: docker/Dockerfile

services:
  db:
    image: localhost/roomwise/db:${ROOMWISE_TAG:-latest}
    build: { <<: *build, target: db }
    network_mode: host
    environment:
      PGPORT: "${ROOMWISE_DB_PORT:-5432}"
      PGLISTEN: 127.0.0.1
      POSTGRES_USER: roomwise
      POSTGRES_DB: roomwise
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -h 127.0.0.1 -p $$PGPORT -U roomwise -d roomwise -q"]
      interval: 2s
      timeout: 3s
      retries: 30
    stop_signal: SIGINT
    stop_grace_period: 20s

  server:
    image: localhost/roomwise/server:${ROOMWISE_TAG:-latest}
    build: { <<: *build, target: server }
    network_mode: host
    depends_on:
      db:
        condition: service_healthy
    environment:
      ROOMWISE_DATABASE_URL: "postgresql://roomwise@127.0.0.1:${ROOMWISE_DB_PORT:-5432}/roomwise"
      ROOMWISE_GRPC_LISTEN: "127.0.0.1:${ROOMWISE_GRPC_PORT:-50051}"
      ROOMWISE_HTTP_LISTEN: "127.0.0.1:${ROOMWISE_HTTP_PORT:-8080}"
      ROOMWISE_SPEED: "${ROOMWISE_SPEED:-60}"
      ROOMWISE_LOG_LEVEL: "${ROOMWISE_LOG_LEVEL:-info}"
    stop_grace_period: 15s

  simulator:
    image: localhost/roomwise/simulator:${ROOMWISE_TAG:-latest}
    build: { <<: *build, target: simulator }
    network_mode: host
    depends_on: [server]
    environment:
      ROOMWISE_SERVER: "127.0.0.1:${ROOMWISE_GRPC_PORT:-50051}"
      ROOMWISE_LISTEN: "127.0.0.1:${ROOMWISE_SIM_PORT:-50061}"
      ROOMWISE_WORKLOAD_RATE: "${ROOMWISE_WORKLOAD_RATE:-0}"
      ROOMWISE_SEED: "${ROOMWISE_SEED:-1}"
      ROOMWISE_LOG_LEVEL: "${ROOMWISE_LOG_LEVEL:-info}"
    stop_grace_period: 10s

  # Scale with --scale agent=N. Each replica is its own robot: robot-<container id> (see
  # docker/agent-entrypoint.sh); set ROOMWISE_ROBOT_ID only when running a single agent.
  agent:
    image: localhost/roomwise/agent:${ROOMWISE_TAG:-latest}
    build: { <<: *build, target: agent }
    network_mode: host
    depends_on: [server, simulator]
    environment:
      ROOMWISE_SERVER: "127.0.0.1:${ROOMWISE_GRPC_PORT:-50051}"
      ROOMWISE_SIM: "127.0.0.1:${ROOMWISE_SIM_PORT:-50061}"
      ROOMWISE_LOG_LEVEL: "${ROOMWISE_LOG_LEVEL:-info}"
    stop_grace_period: 10s

volumes:
  pgdata: {}
