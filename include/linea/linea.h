/* Linea's stable C ABI: styling features on subdivision surfaces, for host modellers. */
#ifndef LINEA_LINEA_H
#define LINEA_LINEA_H

/**
 * @file linea.h
 * @brief The whole public interface of Linea, readable top to bottom.
 *
 * Conventions (see docs/c-api.md):
 * - Every function returns a ::linea_status; ::LINEA_OK is 0. After a failure,
 *   linea_last_error_message() holds a sentence naming the parameter at fault.
 * - Handles are opaque pointers. A create call writes the handle through an
 *   out-pointer; the matching release call frees it (NULL is a no-op).
 * - Arrays cross as pointer + count. Results are read count-then-copy: ask for
 *   the count, then pass a buffer of at least that many elements.
 * - A failed call changes nothing: every handle stays as it was.
 * - Coordinates are double, indices are 0-based int32_t.
 * - Distinct handles may be used from different threads at once; one handle
 *   must not be used from two threads at the same time.
 *
 * Example:
 * @code
 * const double p[] = {0,0,0, 1,0,0, 1,1,0, 0,1,0};
 * const int32_t sizes[] = {4};
 * const int32_t verts[] = {0, 1, 2, 3};
 * linea_surface s = NULL;
 * if (linea_surface_create(NULL, p, 4, sizes, 1, verts, 4, &s) != LINEA_OK)
 *   fprintf(stderr, "%s\n", linea_last_error_message());
 * linea_surface_refine(s, 2);
 * linea_surface_release(s);
 * @endcode
 */

#include <stddef.h>
#include <stdint.h>

/** @name Export macro
 * Define LINEA_STATIC when linking the static library. @{ */
#if defined(LINEA_STATIC)
#define LINEA_API
#elif defined(_WIN32)
#if defined(LINEA_BUILDING_LIBRARY)
#define LINEA_API __declspec(dllexport)
#else
#define LINEA_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define LINEA_API __attribute__((visibility("default")))
#else
#define LINEA_API
#endif
/** @} */

#ifdef __cplusplus
extern "C" {
#endif

/** @name Versions
 * The ABI major version is the shared object's SONAME (liblinea.so.MAJOR);
 * it changes only with an incompatible ABI change. @{ */
#define LINEA_VERSION_MAJOR 0 /**< ABI major version. */
#define LINEA_VERSION_MINOR 1 /**< Compatible additions. */
#define LINEA_VERSION_PATCH 0 /**< Fixes. */
/** The version as one number: major * 10000 + minor * 100 + patch. */
#define LINEA_VERSION_NUMBER \
  (LINEA_VERSION_MAJOR * 10000 + LINEA_VERSION_MINOR * 100 + LINEA_VERSION_PATCH)
/** @} */

/** Status of every call. 0 is success; anything else is a failure that
 *  changed nothing. */
typedef enum linea_status {
  LINEA_OK = 0,                     /**< Success. */
  LINEA_ERROR_INVALID_ARGUMENT = 1, /**< A parameter is NULL, NaN, out of its range, or inconsistent. */
  LINEA_ERROR_INVALID_HANDLE = 2,   /**< A handle is NULL, released, or of another kind. */
  LINEA_ERROR_INVALID_MESH = 3,     /**< The mesh is not a valid 2-manifold polygon mesh. */
  LINEA_ERROR_IO = 4,               /**< A file cannot be opened, read or written. */
  LINEA_ERROR_PARSE = 5,            /**< A file is malformed (the message gives the line). */
  LINEA_ERROR_UNSUPPORTED = 6,      /**< Valid request that Linea does not support (e.g. file extension). */
  LINEA_ERROR_BUFFER_TOO_SMALL = 7, /**< A caller buffer is smaller than the count asked for. */
  LINEA_ERROR_OUT_OF_RANGE = 8,     /**< An index or level is outside what exists. */
  LINEA_ERROR_OUT_OF_MEMORY = 9,    /**< An allocation failed; nothing changed. */
  LINEA_ERROR_CANCELLED = 10,       /**< A progress callback asked to stop; nothing changed. */
  LINEA_ERROR_INTERNAL = 11         /**< A bug in Linea; please report the message. */
} linea_status;

/** Linea's version as "MAJOR.MINOR.PATCH" (static storage). */
LINEA_API const char* linea_version(void);

/** The version number of the loaded library, to compare with
 *  ::LINEA_VERSION_NUMBER of the header the caller was compiled with. */
LINEA_API int32_t linea_version_number(void);

/** The message of the last failed call on this thread ("" if none). The
 *  pointer stays valid until the next Linea call on the same thread. */
LINEA_API const char* linea_last_error_message(void);

/** A short constant name for a status, e.g. "LINEA_ERROR_PARSE". */
LINEA_API const char* linea_status_name(linea_status status);

/* ------------------------------------------------------------------------ */
/** @name Surfaces
 * A subdivision surface: a control mesh (any polygons, 2-manifold, with or
 * without boundary), its creases, and its refined levels. @{ */

/** Opaque handle of a subdivision surface. */
typedef struct linea_surface_t* linea_surface;

/** Subdivision scheme. */
typedef enum linea_scheme {
  LINEA_SCHEME_CATMULL_CLARK = 0, /**< Default: any polygons, quads after one step. */
  LINEA_SCHEME_LOOP = 1,          /**< Triangle meshes only. */
  LINEA_SCHEME_BILINEAR = 2       /**< Linear splitting, for inspection. */
} linea_scheme;

/** How boundary vertices are interpolated (OpenSubdiv's rules). */
typedef enum linea_boundary {
  LINEA_BOUNDARY_EDGE_AND_CORNER = 0, /**< Default: boundary edges sharp, valence-2 corners sharp. */
  LINEA_BOUNDARY_EDGE_ONLY = 1,       /**< Boundary edges sharp, corners smooth. */
  LINEA_BOUNDARY_NONE = 2             /**< Boundary faces shrink (no interpolation). */
} linea_boundary;

/** Options for creating a surface; fill with linea_surface_options_init(). */
typedef struct linea_surface_options {
  size_t struct_size;      /**< sizeof(linea_surface_options), set by init. */
  linea_scheme scheme;     /**< Default ::LINEA_SCHEME_CATMULL_CLARK. */
  linea_boundary boundary; /**< Default ::LINEA_BOUNDARY_EDGE_AND_CORNER. */
} linea_surface_options;

/** Fills @p options with defaults and sets struct_size. */
LINEA_API linea_status linea_surface_options_init(linea_surface_options* options);

/** Creates a surface from arrays (all copied).
 * @param options NULL for defaults, else initialised by linea_surface_options_init().
 * @param positions #vertex_count by 3 coordinates.
 * @param vertex_count number of vertices (> 0).
 * @param face_sizes #face_count vertex counts, each ≥ 3.
 * @param face_count number of faces (> 0).
 * @param face_vertices concatenated face loops, sum(face_sizes) indices.
 * @param face_vertex_count length of @p face_vertices.
 * @param out receives the new handle; untouched on failure.
 * Fails with ::LINEA_ERROR_INVALID_MESH (naming the element) for
 * non-manifold edges or vertices, inconsistently oriented faces, repeated
 * indices in a face, faces with fewer than 3 vertices, and with
 * ::LINEA_ERROR_INVALID_ARGUMENT for NULL arrays, out-of-range indices,
 * NaN/Inf coordinates or an empty mesh. Isolated vertices are allowed. */
LINEA_API linea_status linea_surface_create(const linea_surface_options* options,
                                            const double* positions, size_t vertex_count,
                                            const int32_t* face_sizes, size_t face_count,
                                            const int32_t* face_vertices,
                                            size_t face_vertex_count, linea_surface* out);

/** Creates a surface from a mesh file: .obj (with OpenSubdiv's `t crease`,
 * `t corner`, `t interpolateboundary` and `t hole` tags), .ply, .off.
 * Options given here are overridden by tags in the file.
 * @param path file name (UTF-8).
 * @param options NULL for defaults.
 * @param out receives the new handle; untouched on failure. */
LINEA_API linea_status linea_surface_create_from_file(const char* path,
                                                      const linea_surface_options* options,
                                                      linea_surface* out);

/** Creates an independent deep copy of @p surface (refined levels included). */
LINEA_API linea_status linea_surface_clone(linea_surface surface, linea_surface* out);

/** Releases a surface. NULL is a no-op. */
LINEA_API void linea_surface_release(linea_surface surface);

/** Writes level @p level of the surface to a file chosen by extension:
 * .obj (crease and corner tags kept), .ply, .off, .stl (triangulated).
 * @param level 0 for the control mesh, else a level made by linea_surface_refine(). */
LINEA_API linea_status linea_surface_write_file(linea_surface surface, const char* path,
                                                int32_t level);

/** Reads the options the surface was created with (file tags applied). */
LINEA_API linea_status linea_surface_get_options(linea_surface surface,
                                                 linea_surface_options* options);

/** Topological summary of the control mesh. */
typedef struct linea_surface_info {
  size_t struct_size;           /**< sizeof(linea_surface_info): set it before the call. */
  size_t vertex_count;          /**< Vertices (isolated ones included). */
  size_t face_count;            /**< Faces. */
  size_t edge_count;            /**< Distinct edges. */
  size_t boundary_edge_count;   /**< Edges with one face. */
  size_t boundary_loop_count;   /**< Closed boundary loops (holes). */
  size_t component_count;       /**< Connected components (by faces). */
  int32_t euler_characteristic; /**< V − E + F over vertices used by faces. */
  int32_t genus;                /**< Genus if connected and orientable, else -1. */
  size_t crease_edge_count;     /**< Edges with sharpness > 0. */
  size_t corner_vertex_count;   /**< Vertices with sharpness > 0. */
  size_t extraordinary_vertex_count; /**< Valence ≠ 4 inside (≠ 3 on boundary, 2 at corners) for quads; ≠ 6 for Loop. */
  size_t non_quad_face_count;   /**< Faces that are not quads. */
  int32_t refined_level;        /**< Highest refined level held (0 if none). */
} linea_surface_info;

/** Fills @p info (whose struct_size the caller sets to sizeof(linea_surface_info)). */
LINEA_API linea_status linea_surface_get_info(linea_surface surface, linea_surface_info* info);

/** @} */

/* ------------------------------------------------------------------------ */
/** @name Creases
 * Semi-sharp creases (sharpness in [0, 10]; 10 and above is infinitely
 * sharp) on control-mesh edges and vertices, kept through refinement by
 * OpenSubdiv's rules. Setting a crease drops the refined levels. @{ */

/** Sets the sharpness of the edge (v0, v1); 0 removes the crease. */
LINEA_API linea_status linea_surface_set_edge_sharpness(linea_surface surface, int32_t v0,
                                                        int32_t v1, double sharpness);
/** Reads the sharpness of the edge (v0, v1) into @p sharpness. */
LINEA_API linea_status linea_surface_get_edge_sharpness(linea_surface surface, int32_t v0,
                                                        int32_t v1, double* sharpness);
/** Sets the corner sharpness of vertex @p v; 0 removes it. */
LINEA_API linea_status linea_surface_set_vertex_sharpness(linea_surface surface, int32_t v,
                                                          double sharpness);
/** Reads the corner sharpness of vertex @p v into @p sharpness. */
LINEA_API linea_status linea_surface_get_vertex_sharpness(linea_surface surface, int32_t v,
                                                          double* sharpness);

/** Number of edges with sharpness > 0 at level @p level (0 = control mesh). */
LINEA_API linea_status linea_surface_level_crease_count(linea_surface surface, int32_t level,
                                                        size_t* count);
/** Copies the creased edges of a level: @p edge_vertices gets 2 indices per
 * edge, @p sharpness one value per edge; @p capacity is the number of edges
 * both buffers hold. */
LINEA_API linea_status linea_surface_level_creases(linea_surface surface, int32_t level,
                                                   int32_t* edge_vertices, double* sharpness,
                                                   size_t capacity);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Refinement
 * Uniform refinement with OpenSubdiv Far in double precision. Level 0 is the
 * control mesh; levels 1..n exist after linea_surface_refine(s, n). @{ */

/** Refines uniformly to level @p level (0..10). Levels already held are
 * recomputed only when the control mesh or creases changed. */
LINEA_API linea_status linea_surface_refine(linea_surface surface, int32_t level);

/** Counts of level @p level: vertices, faces, and the length of its face-vertex list. */
LINEA_API linea_status linea_surface_level_counts(linea_surface surface, int32_t level,
                                                  size_t* vertex_count, size_t* face_count,
                                                  size_t* face_vertex_count);

/** Copies the vertex positions of a level: @p capacity is the number of
 * vertices @p positions holds (3 doubles each). */
LINEA_API linea_status linea_surface_level_positions(linea_surface surface, int32_t level,
                                                     double* positions, size_t capacity);

/** Copies the faces of a level: @p face_sizes holds @p face_capacity entries,
 * @p face_vertices holds @p face_vertex_capacity indices. */
LINEA_API linea_status linea_surface_level_faces(linea_surface surface, int32_t level,
                                                 int32_t* face_sizes, size_t face_capacity,
                                                 int32_t* face_vertices,
                                                 size_t face_vertex_capacity);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Limit surface
 * Points of the limit surface, evaluated exactly by OpenSubdiv. @{ */

/** Evaluates the limit surface at (u, v) of control face @p face.
 * Quads use u, v in [0,1]²; triangles the barycentric (u, v, 1−u−v) with
 * u, v ≥ 0, u + v ≤ 1; an n-gon uses OpenSubdiv's quadrangulated
 * parameterisation (Bfr::Parameterization).
 * @param position 3 doubles, required.
 * @param du, dv 3 doubles each, or NULL: first derivatives.
 * @param normal 3 doubles or NULL: unit normal (du × dv normalised). */
LINEA_API linea_status linea_surface_limit_evaluate(linea_surface surface, int32_t face,
                                                    double u, double v, double* position,
                                                    double* du, double* dv, double* normal);

/** Limit position (and optionally unit normal) of every vertex of level
 * @p level; @p capacity is the number of vertices each buffer holds.
 * @param normals NULL or 3 doubles per vertex. */
LINEA_API linea_status linea_surface_limit_points(linea_surface surface, int32_t level,
                                                  double* positions, double* normals,
                                                  size_t capacity);
/** @} */

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* LINEA_LINEA_H */
