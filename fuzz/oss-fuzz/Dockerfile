# OSS-Fuzz / ClusterFuzzLite builder image for dexrot (see fuzz/README.md,
# "Scaling out"). The build script is the repository's fuzz/oss-fuzz/build.sh.
FROM gcr.io/oss-fuzz-base/base-builder:ubuntu-24-04
RUN apt-get update && apt-get install -y --no-install-recommends \
      cmake ninja-build pkg-config zip \
      libgmp-dev libmpfr-dev libboost-dev libcgal-dev nlohmann-json3-dev
# OSS-Fuzz clones the repository; for ClusterFuzzLite (.clusterfuzzlite/Dockerfile)
# replace this line by: COPY . $SRC/dexrot
RUN git clone --depth 1 https://example.invalid/dexrot.git $SRC/dexrot
RUN cp $SRC/dexrot/fuzz/oss-fuzz/build.sh $SRC/build.sh
WORKDIR $SRC/dexrot
