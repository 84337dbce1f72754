# sphcutd with its store (SQLite + HDF5 results) on a named volume.
#   docker compose -f deploy/compose.yaml up -d
#   sphcut characterize --server localhost:50051 --material AA7075-T6 --edge-radius-um 20 --feeds-um 50,200,250
services:
  sphcutd:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    image: sphcut:latest
    command: ["--workers", "1", "--threads-per-job", "4", "--max-queued", "64"]
    ports:
      - "50051:50051"
    volumes:
      - sphcut-data:/var/lib/sphcut
    stop_grace_period: 30s
    restart: unless-stopped
    healthcheck:  # grpc.health.v1 is served; a TCP probe needs no extra tools in the image
      test: ["CMD-SHELL", "bash -c 'exec 3<>/dev/tcp/127.0.0.1/50051'"]
      interval: 30s
      timeout: 5s
volumes:
  sphcut-data:
