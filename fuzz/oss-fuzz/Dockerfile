# SPDX-License-Identifier: MIT
# OSS-Fuzz project image: the base builder, the build dependencies, the sources, build.sh.
FROM gcr.io/oss-fuzz-base/base-builder

# >>> SET BEFORE SUBMITTING: the public git repository of sweepcircle (also main_repo in
# >>> project.yaml). The value below is a placeholder, not a real repository.
ARG SWEEPCIRCLE_REPOSITORY=https://github.com/REPLACE-WITH-OWNER/sweepcircle.git

# The project needs CMake >= 3.25 (newer than the image's apt), Boost >= 1.71 headers
# (Multiprecision) and zip for the seed corpora. GMP and CGAL are not used (see build.sh).
RUN apt-get update && apt-get install -y --no-install-recommends libboost-dev zip && \
    pip3 install --no-cache-dir "cmake>=3.25"
RUN git clone --depth 1 "$SWEEPCIRCLE_REPOSITORY" $SRC/sweepcircle
WORKDIR $SRC/sweepcircle
COPY build.sh $SRC/
