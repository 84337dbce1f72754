# sphcutd in a Debian 12 image built from Debian packages only (nothing downloaded by the build).
#   docker build -f deploy/Dockerfile -t sphcut .
#   docker run -p 50051:50051 -v sphcut-data:/var/lib/sphcut sphcut
FROM debian:12 AS build
COPY deploy/packages.txt /tmp/packages.txt
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      $(grep -vE '^\s*(#|$)' /tmp/packages.txt) \
 && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DSPHCUT_BUILD_BENCH=OFF -DSPHCUT_BUILD_TESTS=OFF \
 && cmake --build /build -j"$(nproc)" --target sphcutd sphcut

FROM debian:12
# Runtime libraries only (the -dev packages' shared-library counterparts).
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libhdf5-cpp-103-1 libhdf5-103-1 libspdlog1.10 libfmt9 \
      libsqlite3-0 libpng16-16 libgomp1 ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --home /var/lib/sphcut sphcut && mkdir -p /var/lib/sphcut && chown sphcut /var/lib/sphcut
COPY --from=build /build/bin/sphcutd /build/bin/sphcut /usr/local/bin/
USER sphcut
VOLUME /var/lib/sphcut
EXPOSE 50051
# SIGTERM (docker stop) shuts down cleanly: running jobs are re-queued in the store.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/sphcutd", "--listen", "0.0.0.0:50051", "--data-dir", "/var/lib/sphcut"]
CMD ["--workers", "1", "--threads-per-job", "4"]
