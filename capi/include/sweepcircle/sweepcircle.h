/* SPDX-License-Identifier: MIT */
/* sweepcircle: the C API (C99, also valid C++). Link sweepcircle::c (CMake) or
 * `pkg-config --libs sweepcircle`.
 *
 * The ABI is kept plain so Fortran (iso_c_binding) can call it directly: pointers, size_t
 * counts, uint32_t indices, int status codes, structs of those. No global state; every
 * function is reentrant. No C++ exception ever crosses this boundary.
 *
 *   double xy[] = {x0, y0, x1, y1, ...};             n points, 2n doubles
 *   sweepcircle_triangulation t = SWEEPCIRCLE_TRIANGULATION_INIT;
 *   sweepcircle_error err;
 *   if (sweepcircle_triangulate(xy, n, NULL, &t, &err) != SWEEPCIRCLE_OK) {
 *     fprintf(stderr, "%s\n", err.message);          err.index names a bad point
 *   }
 *   ... t.triangles[3*i + k], t.halfedges[e], t.hull[j], t.vertex_of[p] ...
 *   sweepcircle_triangulation_free(&t);
 *
 * Refilling: sweepcircle_triangulate() on a struct that still holds an earlier result frees that
 * result first, so a remeshing loop may call it again and again on one struct and free once at
 * the end (see sweepcircle_triangulate). Statistics: options.collect_stats, then
 * sweepcircle_triangulation_stats().
 *
 * Indices are 0-based input point indices, as in the C++ sweepcircle::Triangulation
 * (see <sweepcircle/triangulation_types.h>, which documents every array).
 */
#ifndef SWEEPCIRCLE_SWEEPCIRCLE_H
#define SWEEPCIRCLE_SWEEPCIRCLE_H

#include <stddef.h>
#include <stdint.h>

#if defined(SWEEPCIRCLE_C_SHARED) && defined(_WIN32)
#  ifdef SWEEPCIRCLE_C_BUILDING
#    define SWEEPCIRCLE_C_API __declspec(dllexport)
#  else
#    define SWEEPCIRCLE_C_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__)
#  define SWEEPCIRCLE_C_API __attribute__((visibility("default")))
#else
#  define SWEEPCIRCLE_C_API
#endif

/* Seen from C++ the functions are noexcept: nothing is thrown across this API. */
#if defined(__cplusplus) && __cplusplus >= 201103L
#  define SWEEPCIRCLE_C_NOEXCEPT noexcept
#else
#  define SWEEPCIRCLE_C_NOEXCEPT
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. Every function that can fail returns one of these as an int. */
enum {
  SWEEPCIRCLE_OK = 0,
  SWEEPCIRCLE_INVALID_ARGUMENT = 1,  /* a NULL pointer where an array is needed, bad option */
  SWEEPCIRCLE_NON_FINITE_INPUT = 2,  /* a NaN or infinite coordinate; error.index names the point */
  SWEEPCIRCLE_TOO_MANY_POINTS = 3,   /* more than 715827882 points (32-bit half-edge ids) */
  SWEEPCIRCLE_OUT_OF_MEMORY = 4,
  SWEEPCIRCLE_NOT_DELAUNAY = 5,      /* sweepcircle_verify*: the triangulation is invalid */
  SWEEPCIRCLE_INTERNAL_ERROR = 6     /* a bug in sweepcircle: please report error.message */
};

/* "No half-edge": halfedges[e] of a hull half-edge. Equals sweepcircle::Triangulation::none. */
#define SWEEPCIRCLE_NONE UINT32_C(0xffffffff)

/* Length of sweepcircle_error.message, including the terminating NUL. */
#define SWEEPCIRCLE_MESSAGE_SIZE 256

/* Filled by every function taking a sweepcircle_error* (which may be NULL). A fixed buffer,
 * so reporting needs no allocation, not even for SWEEPCIRCLE_OUT_OF_MEMORY. */
typedef struct sweepcircle_error {
  int status;      /* the same value the function returned */
  size_t index;    /* SWEEPCIRCLE_NON_FINITE_INPUT: the first bad point; otherwise SIZE_MAX */
  size_t count;    /* SWEEPCIRCLE_NOT_DELAUNAY: the number of violations found; otherwise 0 */
  char message[SWEEPCIRCLE_MESSAGE_SIZE];  /* NUL-terminated; "" on success */
} sweepcircle_error;

/* Basin heuristics (paper, Section 3.2); the result is the same triangulation with any. */
enum {
  SWEEPCIRCLE_BASIN_NONE = 0,
  SWEEPCIRCLE_BASIN_ANGLE = 1,
  SWEEPCIRCLE_BASIN_RATIO = 2  /* default */
};

/* Which algorithm runs (sweepcircle::Algorithm); the triangles are the same with any. */
enum {
  SWEEPCIRCLE_ALGORITHM_AUTOMATIC = 0,  /* the sweep under a work budget (default) */
  SWEEPCIRCLE_ALGORITHM_SWEEP = 1,      /* the paper's sweep alone */
  SWEEPCIRCLE_ALGORITHM_INCREMENTAL = 2 /* randomised incremental insertion alone */
};

/* Options; NULL means the defaults. Start from sweepcircle_options_default(). */
typedef struct sweepcircle_options {
  double hash_k;   /* k in the frontier hash size 1 + floor(n / k); 0 = cbrt(n) (default) */
  int basin;       /* SWEEPCIRCLE_BASIN_*; default SWEEPCIRCLE_BASIN_RATIO */
  int canonical;   /* nonzero (default): break cocircular ties canonically */
  int algorithm;   /* SWEEPCIRCLE_ALGORITHM_*; default SWEEPCIRCLE_ALGORITHM_AUTOMATIC */
  int collect_stats; /* nonzero: keep the statistics (sweepcircle_triangulation_stats); default 0 */
} sweepcircle_options;

/* Length of sweepcircle_stats.switch_reason, including the terminating NUL. */
#define SWEEPCIRCLE_REASON_SIZE 128

/* The run's statistics (the C++ sweepcircle::Stats, <sweepcircle/triangulation_types.h>, which
 * documents each figure), from sweepcircle_triangulation_stats(). */
typedef struct sweepcircle_stats {
  size_t sites;                     /* distinct points swept */
  uint64_t incircle_tests;
  uint64_t orient2d_tests;
  uint64_t flips;
  uint64_t legalized_triangles;
  uint64_t table_searches;
  uint64_t list_searches;
  uint64_t walk_triangles;
  uint64_t basins_found;
  uint64_t basin_triangles;
  uint64_t finalization_triangles;
  uint64_t deferred_sites;
  uint64_t walk_steps;
  size_t hash_size;
  int algorithm_used;               /* SWEEPCIRCLE_ALGORITHM_SWEEP or _INCREMENTAL */
  size_t switched_after_sites;      /* automatic: sites swept before switching (0: no switch) */
  char switch_reason[SWEEPCIRCLE_REASON_SIZE]; /* why it switched; "" when it did not */
  size_t frontier_largest;          /* largest sampled frontier size (0: not sampled) */
  size_t frontier_final;            /* the last sampled frontier size */
  double seconds_initialization;
  double seconds_triangulation;
  double seconds_finalization;
} sweepcircle_stats;

/* A triangulation. The arrays belong to the library: release them with
 * sweepcircle_triangulation_free(). After a failed sweepcircle_triangulate() every pointer is
 * NULL and every count 0, so freeing is always safe. Initialise a new one with
 * SWEEPCIRCLE_TRIANGULATION_INIT (or all zero bytes). A copy of the struct shares the arrays:
 * free exactly one of the copies, and do not refill or free the others afterwards. */
typedef struct sweepcircle_triangulation {
  size_t num_points;      /* n, as passed in */
  size_t num_triangles;
  uint32_t* triangles;    /* 3 * num_triangles vertex indices, counter-clockwise per triangle */
  uint32_t* halfedges;    /* 3 * num_triangles: the opposite half-edge or SWEEPCIRCLE_NONE */
  size_t num_hull;
  uint32_t* hull;         /* num_hull convex-hull vertices, counter-clockwise (collinear input:
                             the distinct points in order along the line) */
  uint32_t* vertex_of;    /* num_points: the index each point was merged into (exact duplicates
                             map to the smallest index with the same coordinates) */
  void* internal_;        /* owned storage; do not touch */
  uintptr_t check_;       /* tells a result of this library from uninitialised memory */
} sweepcircle_triangulation;

/* An empty triangulation: `sweepcircle_triangulation t = SWEEPCIRCLE_TRIANGULATION_INIT;` */
#define SWEEPCIRCLE_TRIANGULATION_INIT {0, 0, NULL, NULL, 0, NULL, NULL, NULL, 0}

/* The library version, "MAJOR.MINOR.PATCH". */
SWEEPCIRCLE_C_API const char* sweepcircle_version(void) SWEEPCIRCLE_C_NOEXCEPT;

/* A fixed English name of a status code ("ok", "non-finite input", ...), its own for every
 * code of this header and of sweepcircle_constrained.h; "unknown status" otherwise. Never NULL. */
SWEEPCIRCLE_C_API const char* sweepcircle_status_string(int status) SWEEPCIRCLE_C_NOEXCEPT;

/* Fills *options with the defaults. */
SWEEPCIRCLE_C_API void sweepcircle_options_default(sweepcircle_options* options)
    SWEEPCIRCLE_C_NOEXCEPT;

/* Delaunay triangulation of n points xy[2i], xy[2i+1] (xy may be NULL when n == 0): the
 * triangulation of their convex hull. options may be NULL. On success returns SWEEPCIRCLE_OK
 * and fills *out; otherwise *out is emptied and *error (when not NULL) says why. Fewer than 3
 * distinct or all collinear points give no triangles and succeed. Exact: every decision is made
 * with exact predicates.
 * If *out still holds a result of an earlier call (not freed), that result is freed first:
 * calling this again on the same struct never leaks. A result is recognised by a check value
 * kept in the struct, so an uninitialised struct is simply overwritten (memory checkers such as
 * MSan or Valgrind report that read: initialise with SWEEPCIRCLE_TRIANGULATION_INIT). */
SWEEPCIRCLE_C_API int sweepcircle_triangulate(const double* xy, size_t n,
                                              const sweepcircle_options* options,
                                              sweepcircle_triangulation* out,
                                              sweepcircle_error* error) SWEEPCIRCLE_C_NOEXCEPT;

/* Releases the arrays of *t and empties it (idempotent; t may be NULL). */
SWEEPCIRCLE_C_API void sweepcircle_triangulation_free(sweepcircle_triangulation* t)
    SWEEPCIRCLE_C_NOEXCEPT;

/* The statistics of the run that made *t (which options.collect_stats must have asked for).
 * Returns SWEEPCIRCLE_OK and fills *stats, or SWEEPCIRCLE_INVALID_ARGUMENT (NULL pointers, *t
 * holds no result, or the statistics were not collected). */
SWEEPCIRCLE_C_API int sweepcircle_triangulation_stats(const sweepcircle_triangulation* t,
                                                      sweepcircle_stats* stats,
                                                      sweepcircle_error* error)
    SWEEPCIRCLE_C_NOEXCEPT;

/* The exact verifier on plain arrays: is (triangles, halfedges) the Delaunay triangulation of
 * the n points xy? halfedges may be NULL (then they are derived from the triangles). Returns
 * SWEEPCIRCLE_OK when valid, SWEEPCIRCLE_NOT_DELAUNAY when not (error->message then holds the
 * first violations, error->count their number), or another code when it could not check
 * (bad arguments, non-finite input, out of memory). */
SWEEPCIRCLE_C_API int sweepcircle_verify(const double* xy, size_t n, const uint32_t* triangles,
                                         size_t num_triangles, const uint32_t* halfedges,
                                         sweepcircle_error* error) SWEEPCIRCLE_C_NOEXCEPT;

/* sweepcircle_verify for other numberings: triangles[] holds point numbers counted from
 * first_index (0 or 1; 1 for Fortran), halfedges are derived, and error->message names points
 * and triangles counted from first_index too. */
SWEEPCIRCLE_C_API int sweepcircle_verify_numbered(const double* xy, size_t n,
                                                  const uint32_t* triangles, size_t num_triangles,
                                                  int first_index, sweepcircle_error* error)
    SWEEPCIRCLE_C_NOEXCEPT;

/* The same for a result of sweepcircle_triangulate(), also checking its hull and vertex_of
 * (the C++ sweepcircle::verify overload taking a whole Triangulation). */
SWEEPCIRCLE_C_API int sweepcircle_verify_triangulation(const double* xy, size_t n,
                                                       const sweepcircle_triangulation* t,
                                                       sweepcircle_error* error)
    SWEEPCIRCLE_C_NOEXCEPT;

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif /* SWEEPCIRCLE_SWEEPCIRCLE_H */
