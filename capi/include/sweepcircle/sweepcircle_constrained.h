/* SPDX-License-Identifier: MIT */
/* sweepcircle: the C API of the constrained Delaunay triangulation (C99, also valid C++):
 * points plus segments (a planar straight-line graph), holes and regions, as the C++
 * sweepcircle::triangulate_constrained (<sweepcircle/constrained.h> documents every array).
 *
 *   uint32_t seg[] = {a0, b0, a1, b1, ...};            m segments, 2m 0-based point indices
 *   sweepcircle_cdt t;
 *   if (sweepcircle_triangulate_constrained(xy, n, seg, m, NULL, &t, &err) != SWEEPCIRCLE_OK)
 *     ... err.message; crossing segments: SWEEPCIRCLE_SEGMENTS_CROSS, err.index and
 *         err.count hold the two segment indices ...
 *   ... t.triangles, t.halfedges, t.segment_of, t.region, t.vertices ...
 *   sweepcircle_cdt_free(&t);
 */
#ifndef SWEEPCIRCLE_SWEEPCIRCLE_CONSTRAINED_H
#define SWEEPCIRCLE_SWEEPCIRCLE_CONSTRAINED_H

#include "sweepcircle.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes of the constrained call, beside the ones of sweepcircle.h. */
#define SWEEPCIRCLE_SEGMENTS_CROSS 20  /* two segments cross: error.index < error.count name them */
#define SWEEPCIRCLE_BAD_SEGMENT 21     /* a segment names a point >= n: error.index names it */
#define SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY 22  /* sweepcircle_verify_constrained: invalid */

/* Which triangles are kept (sweepcircle::DomainRule). */
enum {
  SWEEPCIRCLE_DOMAIN_CONVEX_HULL = 0,     /* all of them (default); hole seeds still eat */
  SWEEPCIRCLE_DOMAIN_REMOVE_EXTERIOR = 1, /* Triangle's -p: the exterior eaten up to segments */
  SWEEPCIRCLE_DOMAIN_EVEN_ODD = 2         /* triangles at even depth (segments crossed) eaten */
};

/* What to do when two segments cross (sweepcircle::CrossingPolicy). */
enum {
  SWEEPCIRCLE_CROSSINGS_REJECT = 0, /* SWEEPCIRCLE_SEGMENTS_CROSS naming both (default) */
  SWEEPCIRCLE_CROSSINGS_SPLIT = 1   /* the crossing point, rounded, added as a vertex; when a
                                       split cannot be done, SWEEPCIRCLE_SEGMENTS_CROSS with
                                       both segments and the reason in error.message */
};

/* Options; NULL means the defaults (all zero). */
typedef struct sweepcircle_cdt_options {
  int domain;             /* SWEEPCIRCLE_DOMAIN_* */
  const double* holes;    /* num_holes seeds, x and y each */
  size_t num_holes;
  const double* regions;  /* num_regions seeds, 4 doubles each: x, y, attribute, max area */
  size_t num_regions;
  int crossings;          /* SWEEPCIRCLE_CROSSINGS_* */
} sweepcircle_cdt_options;

/* A constrained triangulation; the arrays belong to the library (sweepcircle_cdt_free). */
typedef struct sweepcircle_cdt {
  size_t num_points;      /* n, as passed in */
  size_t num_vertices;    /* num_points, then any vertex the algorithm added */
  double* vertices;       /* 2 * num_vertices coordinates */
  size_t num_triangles;
  uint32_t* triangles;    /* 3 * num_triangles vertex indices, counter-clockwise */
  uint32_t* halfedges;    /* 3 * num_triangles: opposite half-edge or SWEEPCIRCLE_NONE */
  uint32_t* segment_of;   /* 3 * num_triangles: the input segment an edge lies on, or NONE */
  uint32_t* region;       /* num_triangles: the index of its region seed, or NONE */
  size_t num_hull;
  uint32_t* hull;         /* convex hull of the vertices, counter-clockwise */
  uint32_t* vertex_of;    /* num_points: the index each point was merged into */
  void* internal_;        /* owned storage; do not touch */
} sweepcircle_cdt;

/* The constrained Delaunay triangulation of the n points xy and the m segments
 * segments[2k], segments[2k+1]. Exact. On failure *out is emptied and *error says why. */
SWEEPCIRCLE_C_API int sweepcircle_triangulate_constrained(const double* xy, size_t n,
                                                          const uint32_t* segments, size_t m,
                                                          const sweepcircle_cdt_options* options,
                                                          sweepcircle_cdt* out,
                                                          sweepcircle_error* error)
    SWEEPCIRCLE_C_NOEXCEPT;

/* Releases the arrays of *t and empties it (idempotent; t may be NULL). */
SWEEPCIRCLE_C_API void sweepcircle_cdt_free(sweepcircle_cdt* t) SWEEPCIRCLE_C_NOEXCEPT;

/* The exact verifier (sweepcircle::verify_constrained) on a result, the same segments and
 * options: SWEEPCIRCLE_OK, or SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY with the first violations
 * in error->message and their number in error->count. */
SWEEPCIRCLE_C_API int sweepcircle_verify_constrained(const sweepcircle_cdt* t, const uint32_t* segments,
                                                     size_t m, const sweepcircle_cdt_options* options,
                                                     sweepcircle_error* error) SWEEPCIRCLE_C_NOEXCEPT;

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif /* SWEEPCIRCLE_SWEEPCIRCLE_CONSTRAINED_H */
