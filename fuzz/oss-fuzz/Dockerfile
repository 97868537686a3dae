# OSS-Fuzz project image: the base builder, the build dependencies, the sources, build.sh.
FROM gcr.io/oss-fuzz-base/base-builder
# The project needs CMake >= 3.25 (newer than the image's apt); Boost headers (Multiprecision);
# zip for the seed corpora. GMP/CGAL are not used in OSS-Fuzz builds (see build.sh).
RUN apt-get update && apt-get install -y --no-install-recommends libboost-dev zip && \
    pip3 install --no-cache-dir "cmake>=3.25"
RUN git clone --depth 1 https://github.com/sweepcircle/sweepcircle $SRC/sweepcircle
WORKDIR $SRC/sweepcircle
COPY build.sh $SRC/
