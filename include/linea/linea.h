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
 * @param positions @p vertex_count by 3 coordinates.
 * @param vertex_count number of vertices (> 0).
 * @param face_sizes @p face_count vertex counts, each ≥ 3.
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
 * @param surface the surface to write.
 * @param path output file name (UTF-8); its extension picks the format.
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
 * both buffers hold. With no creases and capacity 0 both buffers may be NULL. */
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

/** Maps a control-mesh vertex path to the vertex path along the same edges
 * at level @p level: each refinement step turns [a, b, ...] into
 * [child(a), child(edge ab), child(b), ...], so an open path of n vertices
 * has 2^level (n − 1) + 1 at that level and a closed one 2^level n. This is
 * the directrix of an insertion at linea_sweep_params::insertion_level =
 * @p level. Call it first with @p level_path NULL and @p capacity 0 for the
 * count. Nothing is written on failure.
 * @param surface the surface.
 * @param level 0 for the control mesh, else a level made by linea_surface_refine()
 *        (::LINEA_ERROR_OUT_OF_RANGE otherwise).
 * @param path @p path_count control-mesh vertex indices; consecutive vertices
 *        share an edge (::LINEA_ERROR_INVALID_ARGUMENT naming path[i] otherwise).
 * @param path_count number of path vertices (@p path may be NULL when 0).
 * @param closed non-zero when the path closes: the last and first vertices
 *        share an edge too (a last vertex repeating the first is dropped).
 * @param level_path receives the level's vertex indices, or NULL to ask for the count.
 * @param capacity number of indices @p level_path holds
 *        (::LINEA_ERROR_BUFFER_TOO_SMALL when fewer than needed).
 * @param level_path_count receives the number of indices of the level's path. */
LINEA_API linea_status linea_surface_level_path(linea_surface surface, int32_t level,
                                                const int32_t* path, size_t path_count,
                                                int32_t closed, int32_t* level_path,
                                                size_t capacity, size_t* level_path_count);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Limit surface
 * Points of the limit surface, evaluated exactly by OpenSubdiv. @{ */

/** Evaluates the limit surface at (u, v) of control face @p face.
 * The domain is OpenSubdiv's Bfr::Parameterization of the face: a quad
 * uses u, v in [0,1]²; under Loop a triangle uses u, v ≥ 0, u + v ≤ 1;
 * other faces (triangles under Catmull-Clark included) are split into
 * quadrilateral sub-faces (see docs/c-api.md).
 * @param surface the surface to evaluate.
 * @param face index of a control-mesh face.
 * @param u, v parameter of the point inside @p face.
 * @param position 3 doubles, required.
 * @param du, dv 3 doubles each, or NULL: first derivatives.
 * @param normal 3 doubles or NULL: unit normal (du × dv normalised). */
LINEA_API linea_status linea_surface_limit_evaluate(linea_surface surface, int32_t face,
                                                    double u, double v, double* position,
                                                    double* du, double* dv, double* normal);

/** Limit position (and optionally unit normal) of every vertex of level
 * @p level; @p capacity is the number of vertices each buffer holds.
 * @param surface the surface to evaluate.
 * @param level 0 for the control mesh, else a level made by linea_surface_refine().
 * @param positions 3 doubles per vertex, required.
 * @param normals NULL or 3 doubles per vertex.
 * @param capacity number of vertices each of @p positions and @p normals holds. */
LINEA_API linea_status linea_surface_limit_points(linea_surface surface, int32_t level,
                                                  double* positions, double* normals,
                                                  size_t capacity);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Sweep-like features
 * Rib, groove, bump and cavity along a path of control-mesh edges: a planar
 * section swept along the directrix, scaled by a function of arc length,
 * glued into the surface in place of the directrix. Every failed check is
 * listed at once in a ::linea_diagnostics handle; a refused insertion
 * changes nothing. @{ */

/** Feature class. Groove, cavity and pocket go into the surface. */
typedef enum linea_feature_class {
  LINEA_FEATURE_RIB = 0,    /**< Open section along a path; full-size ends. */
  LINEA_FEATURE_GROOVE = 1, /**< A rib into the surface. */
  LINEA_FEATURE_BUMP = 2,   /**< Like a rib, vanishing at both ends of an open path. */
  LINEA_FEATURE_CAVITY = 3, /**< A bump into the surface. */
  LINEA_FEATURE_BOSS = 4,   /**< Raises the region inside a closed outline on the surface along directrix_curve. */
  LINEA_FEATURE_POCKET = 5  /**< A boss sunk into the surface. */
} linea_feature_class;

/** How the scale factor varies with arc length along the directrix. */
typedef enum linea_behaviour {
  LINEA_BEHAVIOUR_CONSTANT = 0, /**< sf = k. */
  LINEA_BEHAVIOUR_MONOTONE = 1, /**< sf = k0 + (k1 − k0) · l / L. */
  LINEA_BEHAVIOUR_MIXED = 2     /**< Portions, each constant or monotone. */
} linea_behaviour;

/** What the section's points are. */
typedef enum linea_section_kind {
  LINEA_SECTION_POLYLINE = 0,     /**< The points themselves. */
  LINEA_SECTION_CUBIC_BSPLINE = 1 /**< The control polygon of a cubic B-spline. */
} linea_section_kind;

/** The law of one portion of a mixed behaviour. */
typedef enum linea_portion_law {
  LINEA_PORTION_CONSTANT = 0, /**< sf = k0 over the portion. */
  LINEA_PORTION_MONOTONE = 1  /**< sf from k0 to k1 by arc length. */
} linea_portion_law;

/** One portion of a mixed behaviour, from its start to the next portion's start. */
typedef struct linea_portion {
  int32_t start;         /**< Position on the directrix (0 = its first vertex). */
  linea_portion_law law; /**< Constant or monotone. */
  double k0;             /**< Value at the start (the constant's value). */
  double k1;             /**< Value at the end (monotone only). */
} linea_portion;

/** Parameters of a sweep-like feature; fill with linea_sweep_params_init().
 * Arrays are borrowed for the length of the call only. */
typedef struct linea_sweep_params {
  size_t struct_size;                /**< sizeof(linea_sweep_params), set by init. */
  linea_feature_class feature_class; /**< Default ::LINEA_FEATURE_RIB. */
  const double* section_points;      /**< section_point_count by 3 coordinates, anywhere in space. */
  size_t section_point_count;        /**< At least 2 (3 for a closed section). */
  linea_section_kind section_kind;   /**< Default ::LINEA_SECTION_POLYLINE. */
  int32_t section_closed;            /**< Non-zero for a closed loop (boss, pocket). */
  const int32_t* directrix;          /**< Control-mesh vertex path; consecutive vertices share an edge. */
  size_t directrix_count;            /**< Number of path vertices. */
  int32_t directrix_closed;          /**< Non-zero when the path closes (or repeat the first vertex). */
  linea_behaviour behaviour;         /**< Default ::LINEA_BEHAVIOUR_CONSTANT. */
  double k;                          /**< Constant scale (default 1). */
  double k0;                         /**< Monotone scale at the start (default 1). */
  double k1;                         /**< Monotone scale at the end (default 1). */
  const linea_portion* portions;     /**< Mixed: portion_count portions in order along the path. */
  size_t portion_count;              /**< Number of portions. */
  double alpha;                      /**< Pre-scale of the section (default 1). */
  int32_t scale_width;               /**< Non-zero (default): sf scales the width. */
  int32_t scale_height;              /**< Non-zero (default): sf scales the height. */
  int32_t insertion_level;           /**< -1 (default) or 0: the control mesh; k >= 1: level k of the refined surface, which becomes the control mesh (directrix indices are level-k indices; a surface refined to n > k is refined to n - k again). */
  double crease_sharpness;           /**< Sharpness of the feature's boundary edges (0 = smooth). */
  const double* directrix_curve;     /**< Rib, groove, bump, cavity: instead of a path (directrix_count 0), a polyline near the surface snapped onto an edge path. Boss, pocket: the open curve in space the outline rises along, read relative to its first point. directrix_curve_count by 3. */
  size_t directrix_curve_count;      /**< Points of directrix_curve; a rib's curve is snapped onto the edge path that stays within snap_tolerance. */
  double snap_tolerance;             /**< Largest distance of the snapped path's vertices from the curve. */
} linea_sweep_params;

/** Fills @p params with defaults and sets struct_size.
 * @param params the struct to fill. */
LINEA_API linea_status linea_sweep_params_init(linea_sweep_params* params);

/** Opaque list of diagnostics: every failed check of a feature's parameters. */
typedef struct linea_diagnostics_t* linea_diagnostics;

/** Number of diagnostics in the list.
 * @param diagnostics the list.
 * @param count receives the number. */
LINEA_API linea_status linea_diagnostics_count(linea_diagnostics diagnostics, size_t* count);

/** One diagnostic: a stable code, the parameter it concerns, and a sentence.
 * The strings are owned by the list and valid until it is released.
 * @param diagnostics the list.
 * @param index 0 to count − 1.
 * @param code receives the code (see linea_diagnostic_code_name()), or NULL.
 * @param parameter receives e.g. "k0" or "directrix[3]", or NULL.
 * @param message receives a sentence for a stylist, or NULL. */
LINEA_API linea_status linea_diagnostics_get(linea_diagnostics diagnostics, size_t index,
                                             int32_t* code, const char** parameter,
                                             const char** message);

/** The stable snake_case name of a diagnostic code ("negative_scale"), or "unknown".
 * @param code a code from linea_diagnostics_get(). */
LINEA_API const char* linea_diagnostic_code_name(int32_t code);

/** Releases a diagnostics list. NULL is a no-op.
 * @param diagnostics the list. */
LINEA_API void linea_diagnostics_release(linea_diagnostics diagnostics);

/** Opaque topology edit: what an insertion changed in the control mesh, for a
 * host to apply to its own mesh without rebuilding it. Indices stay compact:
 * after the edit, vertex i is an added vertex if listed among the added
 * vertices, the old vertex `from` if i is the `to` of a moved pair, and the
 * old vertex i otherwise (faces likewise). */
typedef struct linea_edit_t* linea_edit;

/** Sizes of a topology edit and the insertion's report. */
typedef struct linea_edit_summary {
  size_t struct_size;             /**< sizeof(linea_edit_summary): set it before the call. */
  size_t vertices_before;         /**< Control vertices before the edit. */
  size_t vertices_after;          /**< Control vertices after it. */
  size_t faces_before;            /**< Faces before the edit. */
  size_t faces_after;             /**< Faces after it. */
  size_t removed_vertex_count;    /**< Vertices removed (old indices). */
  size_t added_vertex_count;      /**< Vertices added (new indices, with positions). */
  size_t removed_face_count;      /**< Faces removed (old indices). */
  size_t added_face_count;        /**< Faces added (new indices, with loops). */
  size_t added_face_vertex_count; /**< Length of the added faces' loops together. */
  size_t moved_vertex_count;      /**< Kept vertices whose index changed. */
  size_t moved_face_count;        /**< Kept faces whose index changed. */
  size_t influence_face_count;    /**< Faces replaced: the directrix 1-ring, widened ring by ring where the section is wider than the 1-ring. */
  double insert_ms;               /**< Time of the insertion alone, in milliseconds. */
  int32_t insertion_level;        /**< The level the feature went into: the one asked for, a coarser one whose 1-ring holds a section too wide for it, or a finer one where a directrix curve found an edge path. */
  int32_t directrix_embedding;    /**< How the directrix came to run along edges at that level: one of LINEA_DIRECTRIX_* (0 for an edit that is no sweep insertion). Filled when struct_size covers it. */
} linea_edit_summary;

/** linea_edit_summary::directrix_embedding values. */
#define LINEA_DIRECTRIX_VERTEX_PATH 1 /**< Given as a vertex path (boss, pocket: the region's loop). */
#define LINEA_DIRECTRIX_SNAPPED 2     /**< A curve snapped onto an edge path within the tolerance. */
#define LINEA_DIRECTRIX_CUT 3         /**< A curve the insertion level's mesh was cut along, in the same edit. */
#define LINEA_DIRECTRIX_REFINED 4     /**< A curve snapped at a uniformly refined level (insertion_level). */

/** Checks a feature against a surface without changing it: the diagnostics
 * are those linea_surface_insert_sweep() would refuse it with (the directrix
 * curve snapped or cut, level k built, the section's fit in the 1-ring or
 * its outer rings tried), at the cost of preparing the insertion.
 * @param surface the surface.
 * @param params the feature.
 * @param diagnostics receives a new list (empty when everything is valid). */
LINEA_API linea_status linea_surface_check_sweep(linea_surface surface,
                                                 const linea_sweep_params* params,
                                                 linea_diagnostics* diagnostics);

/** Inserts a feature into the control mesh. On success the refined levels
 * held are kept, updated where the feature went (docs/feature-model.md,
 * "Refined levels", gives their numbering). When a check fails the
 * call returns ::LINEA_ERROR_INVALID_ARGUMENT with the first failure as the
 * message, the surface is unchanged, and @p diagnostics (if not NULL)
 * receives every failure.
 * @param surface the surface.
 * @param params the feature.
 * @param edit receives the topology edit, or NULL if not wanted.
 * @param diagnostics receives the list of failures (empty on success), or NULL. */
LINEA_API linea_status linea_surface_insert_sweep(linea_surface surface,
                                                  const linea_sweep_params* params,
                                                  linea_edit* edit, linea_diagnostics* diagnostics);

/** Inserts one feature definition at several selections (a pattern): all
 * members or none. Every member is checked and built before anything
 * changes; members too close to each other are refused. Diagnostics name
 * the member ("selections[2].k"). params->directrix is ignored.
 * @param surface the surface.
 * @param params the feature shared by all members.
 * @param directrices the members' vertex paths, one after the other.
 * @param directrix_counts @p selection_count path lengths.
 * @param directrix_closed NULL (all open) or @p selection_count flags.
 * @param selection_count number of members (> 0).
 * @param edits NULL, or @p selection_count slots receiving each member's edit.
 * @param diagnostics receives the list of failures (empty on success), or NULL. */
LINEA_API linea_status linea_surface_insert_sweep_pattern(
    linea_surface surface, const linea_sweep_params* params, const int32_t* directrices,
    const size_t* directrix_counts, const int32_t* directrix_closed, size_t selection_count,
    linea_edit* edits, linea_diagnostics* diagnostics);

/** How the members of a generated pattern follow each other. */
typedef enum linea_pattern_kind {
  LINEA_PATTERN_TRANSLATION = 0, /**< Each copy moved by step from the one before. */
  LINEA_PATTERN_ROTATION = 1     /**< Each copy turned by angle about the axis. */
} linea_pattern_kind;

/** The transform of a generated pattern; fill with linea_pattern_transform_init(). */
typedef struct linea_pattern_transform {
  size_t struct_size;         /**< sizeof(linea_pattern_transform), set by init. */
  linea_pattern_kind kind;    /**< Default ::LINEA_PATTERN_TRANSLATION. */
  double step[3];             /**< Translation from one copy to the next. */
  double axis_point[3];       /**< Rotation: a point of the axis. */
  double axis_direction[3];   /**< Rotation: the axis direction (default +z). */
  double angle;               /**< Rotation: radians from one copy to the next. */
} linea_pattern_transform;

/** Fills @p transform with defaults and sets struct_size.
 * @param transform the struct to fill. */
LINEA_API linea_status linea_pattern_transform_init(linea_pattern_transform* transform);

/** Inserts @p count copies of a feature: the first along params->directrix,
 * each next one along that directrix moved by the transform, projected back
 * onto the surface and snapped onto an edge path. All members or none, as
 * in linea_surface_insert_sweep_pattern().
 * @param surface the surface.
 * @param params the feature; its directrix is the first member's.
 * @param count number of members (≥ 1).
 * @param transform how the members follow each other.
 * @param edits NULL, or @p count slots receiving each member's edit.
 * @param diagnostics receives the list of failures (empty on success), or NULL. */
LINEA_API linea_status linea_surface_insert_sweep_generated_pattern(
    linea_surface surface, const linea_sweep_params* params, int32_t count,
    const linea_pattern_transform* transform, linea_edit* edits, linea_diagnostics* diagnostics);

/** Fills @p summary (whose struct_size the caller sets).
 * @param edit the edit.
 * @param summary receives the sizes and the report. */
LINEA_API linea_status linea_edit_get_summary(linea_edit edit, linea_edit_summary* summary);

/** Copies the removed vertex and face indices (before the edit, ascending).
 * @param edit the edit.
 * @param vertices receives removed_vertex_count indices, or NULL.
 * @param vertex_capacity size of @p vertices.
 * @param faces receives removed_face_count indices, or NULL.
 * @param face_capacity size of @p faces. */
LINEA_API linea_status linea_edit_removed(linea_edit edit, int32_t* vertices,
                                          size_t vertex_capacity, int32_t* faces,
                                          size_t face_capacity);

/** Copies the added vertices: their indices after the edit and positions.
 * @param edit the edit.
 * @param indices receives added_vertex_count indices.
 * @param positions receives 3 doubles per added vertex.
 * @param capacity number of vertices both buffers hold. */
LINEA_API linea_status linea_edit_added_vertices(linea_edit edit, int32_t* indices,
                                                 double* positions, size_t capacity);

/** Copies the added faces: their indices after the edit and their loops
 * (vertex indices after the edit).
 * @param edit the edit.
 * @param indices receives added_face_count face indices.
 * @param face_sizes receives added_face_count loop sizes.
 * @param face_capacity size of @p indices and @p face_sizes.
 * @param face_vertices receives added_face_vertex_count indices.
 * @param face_vertex_capacity size of @p face_vertices. */
LINEA_API linea_status linea_edit_added_faces(linea_edit edit, int32_t* indices,
                                              int32_t* face_sizes, size_t face_capacity,
                                              int32_t* face_vertices, size_t face_vertex_capacity);

/** Copies the moved pairs (kept elements whose index changed).
 * @param edit the edit.
 * @param vertex_from receives moved_vertex_count old indices, or NULL.
 * @param vertex_to receives the matching new indices, or NULL.
 * @param vertex_capacity size of the vertex buffers.
 * @param face_from receives moved_face_count old indices, or NULL.
 * @param face_to receives the matching new indices, or NULL.
 * @param face_capacity size of the face buffers. */
LINEA_API linea_status linea_edit_moved(linea_edit edit, int32_t* vertex_from, int32_t* vertex_to,
                                        size_t vertex_capacity, int32_t* face_from,
                                        int32_t* face_to, size_t face_capacity);

/** Releases an edit. NULL is a no-op.
 * @param edit the edit. */
LINEA_API void linea_edit_release(linea_edit edit);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Surface analysis and pictures
 * Curvature of the limit surface, and headless pictures of a surface with a
 * curvature or light-line field drawn on it (a deterministic software
 * rasteriser; no GPU, no window). @{ */

/** A scalar field drawn on the surface by linea_surface_render_png(). */
typedef enum linea_field {
  LINEA_FIELD_NONE = 0,       /**< Plain shading, no field. */
  LINEA_FIELD_GAUSSIAN = 1,   /**< Gaussian curvature K of the limit surface. */
  LINEA_FIELD_MEAN = 2,       /**< Mean curvature H of the limit surface. */
  LINEA_FIELD_ISOPHOTE = 3,   /**< Isophote value ⟨N, B⟩ of the limit normal N and light direction B. */
  LINEA_FIELD_REFLECTION = 4, /**< Reflection-line value of the light line A + tB seen from the eye O. */
  LINEA_FIELD_HIGHLIGHT = 5,  /**< Highlight-line value ⟨B × N, A − Q⟩ at point Q: 0 where the normal
                                   line at Q meets the light line A + tB. */
  LINEA_FIELD_SILHOUETTE = 6, /**< Silhouette value ⟨N, (O − Q) / |O − Q|⟩: 0 on the silhouette seen
                                   from the eye O. */
  LINEA_FIELD_DEVIATION = 7   /**< Distance of each point to a reference surface (≥ 0); needs a
                                   reference surface (linea_render_options::reference,
                                   linea_field_options::reference). Subdivision surfaces only. */
} linea_field;

/** Gaussian and mean curvature of the limit surface at every vertex of
 * level @p level (at the limit point of the vertex). Sign convention: with
 * the unit normal N = du × dv / |du × dv|, a sphere with outward normals has
 * H = −1/R and K = 1/R². Where the normal is undefined both values are 0.
 * The vertex count comes from linea_surface_level_counts(). Nothing is
 * written on failure.
 * @param surface the surface to evaluate.
 * @param level 0 for the control mesh, else a level made by linea_surface_refine().
 * @param gaussian NULL or one double per vertex: receives K.
 * @param mean NULL or one double per vertex: receives H (at least one of
 *        @p gaussian and @p mean is required).
 * @param capacity number of vertices each of @p gaussian and @p mean holds. */
LINEA_API linea_status linea_surface_limit_curvature(linea_surface surface, int32_t level,
                                                     double* gaussian, double* mean,
                                                     size_t capacity);

/** Options of linea_surface_render_png(); fill with linea_render_options_init(). */
typedef struct linea_render_options {
  size_t struct_size;         /**< sizeof(linea_render_options), set by init. */
  int32_t width;              /**< Picture width in pixels, 1..8192 (default 800). */
  int32_t height;             /**< Picture height in pixels, 1..8192 (default 600). */
  int32_t level;              /**< Level drawn: -1 (default) for the highest held, else a held level. */
  linea_field field;          /**< Field drawn; ::LINEA_FIELD_NONE (default) for plain shading. */
  double range;               /**< Colours span [−range, range]; ≤ 0 (default): max |value|. */
  int32_t stripes;            /**< Non-zero: black and white bands of the field (isophote stripes
                                   with ::LINEA_FIELD_ISOPHOTE) instead of a colour map; the band
                                   width is range / 10 (max |value| / 10 when range ≤ 0). */
  double light_direction[3];  /**< Light direction B of isophotes and the light line (default 0,0,1). */
  double light_point[3];      /**< A point A of the light line of reflection lines (default 0,0,0). */
  int32_t wireframe;          /**< Non-zero: draw the control mesh over the surface (default 0). */
  int32_t auto_frame;         /**< Non-zero (default): keep the view direction, fit the camera to the surface. */
  double camera_position[3];  /**< Eye position (default 3,−4,2.5); the eye of reflection lines. */
  double camera_target[3];    /**< Point looked at (default 0,0,0). */
  double camera_up[3];        /**< Up direction (default 0,0,1). */
  double field_of_view;       /**< Vertical field of view in degrees, in (0, 180) (default 35). */
  linea_surface reference;    /**< ::LINEA_FIELD_DEVIATION: the surface measured against (default NULL). */
  int32_t reference_level;    /**< Level of @c reference whose limit points and faces are measured
                                   against: -1 (default) for its highest held level. */
  int32_t lines;              /**< Light lines drawn over the surface in black: 0 (default) for none,
                                   else 1..64 level sets of the field at values evenly spaced over
                                   the open range (−range, range); 1 draws the zero level, i.e.
                                   reflection and highlight lines and the silhouette. */
} linea_render_options;

/** Fills @p options with defaults and sets struct_size.
 * @param options the struct to fill. */
LINEA_API linea_status linea_render_options_init(linea_render_options* options);

/** Renders level options->level of the surface (its limit points, shaded
 * with limit normals) headless and writes a PNG file. The same surface and
 * options always give the same bytes. A failed call writes no file.
 * @param surface the surface to draw.
 * @param options NULL for defaults, else initialised by linea_render_options_init().
 * @param path output file name (UTF-8), e.g. "surface.png". */
LINEA_API linea_status linea_surface_render_png(linea_surface surface,
                                                const linea_render_options* options,
                                                const char* path);

/** Principal curvatures and directions of the limit surface at every vertex
 * of level @p level (at the limit point of the vertex), with the sign
 * convention of linea_surface_limit_curvature(): k1 ≥ k2, K = k1 k2,
 * H = (k1 + k2) / 2; direction1 is the unit tangent of k1 and direction2 =
 * N × direction1. At an umbilic (e.g. a sphere) every tangent is principal
 * and the directions are one orthonormal pair. Where the normal is undefined
 * all values are 0. Nothing is written on failure.
 * @param surface the surface to evaluate.
 * @param level 0 for the control mesh, else a level made by linea_surface_refine().
 * @param k1 NULL or one double per vertex: receives the larger principal curvature.
 * @param k2 NULL or one double per vertex: receives the smaller principal curvature.
 * @param direction1 NULL or 3 doubles per vertex: receives the direction of k1.
 * @param direction2 NULL or 3 doubles per vertex: receives the direction of k2
 *        (at least one of the four outputs is required).
 * @param capacity number of vertices each output holds. */
LINEA_API linea_status linea_surface_limit_principal(linea_surface surface, int32_t level,
                                                     double* k1, double* k2, double* direction1,
                                                     double* direction2, size_t capacity);

/** What a field is computed from; fill with linea_field_options_init(). */
typedef struct linea_field_options {
  size_t struct_size;         /**< sizeof(linea_field_options), set by init. */
  linea_field field;          /**< The field; not ::LINEA_FIELD_NONE (default ::LINEA_FIELD_GAUSSIAN). */
  double light_point[3];      /**< A point A of the light line A + tB (default 0,0,0). */
  double light_direction[3];  /**< Light direction B of isophotes and of the light line (default 0,0,1);
                                   must not be zero. */
  double eye[3];              /**< Eye O of reflection lines and silhouettes (default 3,−4,2.5, the
                                   default camera position). */
  linea_surface reference;    /**< ::LINEA_FIELD_DEVIATION: the surface measured against (default NULL). */
  int32_t reference_level;    /**< Level of @c reference measured against: -1 (default) for its
                                   highest held level. */
} linea_field_options;

/** Fills @p options with defaults and sets struct_size.
 * @param options the struct to fill. */
LINEA_API linea_status linea_field_options_init(linea_field_options* options);

/** Values of a field at the limit points of every vertex of level @p level,
 * for a host's own colour map: curvatures as linea_surface_limit_curvature(),
 * light-line values from the limit normals, deviations as
 * linea_surface_deviation(). Isophotes are ⟨N, B⟩ = cos of the angle between
 * the normal and B. Nothing is written on failure.
 * @param surface the surface to evaluate.
 * @param level 0 for the control mesh, else a level made by linea_surface_refine().
 * @param options the field, initialised by linea_field_options_init().
 * @param values receives one double per vertex.
 * @param capacity number of doubles @p values holds. */
LINEA_API linea_status linea_surface_field_values(linea_surface surface, int32_t level,
                                                  const linea_field_options* options,
                                                  double* values, size_t capacity);

/** Unsigned distance of the limit point of every vertex of level @p level of
 * @p surface to @p reference: to the faces of level @p reference_level of
 * the reference drawn on their limit points (polygons split into
 * triangles), so refine the reference for a closer approximation of its
 * limit surface. A surface measured against itself gives 0 everywhere.
 * Nothing is written on failure.
 * @param surface the surface measured, e.g. after a feature.
 * @param level a level held by @p surface.
 * @param reference the surface measured against, e.g. a clone made before the feature.
 * @param reference_level a level held by @p reference, or -1 for its highest.
 * @param distances receives one double per vertex of the level.
 * @param capacity number of doubles @p distances holds. */
LINEA_API linea_status linea_surface_deviation(linea_surface surface, int32_t level,
                                               linea_surface reference, int32_t reference_level,
                                               double* distances, size_t capacity);

/** Light lines of a field as polylines: the level set field = @p value,
 * marched over the faces of level @p level drawn on their limit points.
 * Isophotes at angle θ to B are @p value = cos θ; reflection lines,
 * highlight lines and silhouettes are @p value = 0. Two calls: first with
 * @p points, @p line_sizes and @p closed NULL to learn @p point_count and
 * @p line_count, then with buffers that hold them. Polyline i has
 * line_sizes[i] consecutive points (3 doubles each); closed[i] is 1 when it
 * joins its last point to its first (the first point is not repeated).
 * Nothing is written on failure (a buffer too small included): the first
 * call, which only counts, is the one that tells the sizes.
 * @param surface the surface.
 * @param level 0 for the control mesh, else a level made by linea_surface_refine().
 * @param options the field, initialised by linea_field_options_init().
 * @param value the level of the field, finite.
 * @param point_count receives the total number of points, required.
 * @param line_count receives the number of polylines, required.
 * @param points NULL, or receives the points of every polyline one after the other.
 * @param point_capacity number of points @p points holds.
 * @param line_sizes NULL, or receives the number of points of each polyline.
 * @param closed NULL, or receives 1 for a closed polyline, else 0.
 * @param line_capacity number of polylines @p line_sizes and @p closed each hold. */
LINEA_API linea_status linea_surface_light_lines(linea_surface surface, int32_t level,
                                                 const linea_field_options* options, double value,
                                                 size_t* point_count, size_t* line_count,
                                                 double* points, size_t point_capacity,
                                                 int32_t* line_sizes, int32_t* closed,
                                                 size_t line_capacity);

/** Summary of a field over a region, from linea_surface_field_statistics()
 * and linea_bspline_field_statistics(). Set struct_size before the call. */
typedef struct linea_field_statistics {
  size_t struct_size; /**< sizeof(linea_field_statistics): set it before the call. */
  size_t count;       /**< Samples summarised. */
  double min;         /**< Smallest value. */
  double max;         /**< Largest value. */
  double mean;        /**< Mean value. */
  double rms;         /**< Root mean square, sqrt(mean of the squares). */
} linea_field_statistics;

/** Statistics of a field (as linea_surface_field_values()) over a region of
 * the vertices of level @p level. Nothing is written on failure.
 * @param surface the surface.
 * @param level 0 for the control mesh, else a level made by linea_surface_refine().
 * @param options the field, initialised by linea_field_options_init().
 * @param vertices NULL for every vertex of the level, else @p vertex_count
 *        vertex indices of the level (repeats count again).
 * @param vertex_count number of indices in @p vertices (≥ 1; ignored when NULL).
 * @param statistics receives the summary (set its struct_size first). */
LINEA_API linea_status linea_surface_field_statistics(linea_surface surface, int32_t level,
                                                      const linea_field_options* options,
                                                      const int32_t* vertices, size_t vertex_count,
                                                      linea_field_statistics* statistics);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name B-spline surfaces and character lines
 * Tensor-product (optionally rational) B-spline surfaces with clamped knot
 * vectors, and character lines applied to them by the Force Density Method.
 * Control point (i, j), i along u and j along v, is at index i * count_v + j
 * (3 doubles each). @{ */

/** Opaque handle of a B-spline surface. */
typedef struct linea_bspline_t* linea_bspline;

/** Creates a B-spline surface from arrays (all copied).
 * @param degree_u degree along u, 1..9.
 * @param degree_v degree along v, 1..9.
 * @param count_u control points along u (> degree_u).
 * @param count_v control points along v (> degree_v).
 * @param knots_u @p knot_count_u clamped, non-decreasing knots, or NULL for
 *        clamped uniform knots on [0, 1].
 * @param knot_count_u length of @p knots_u: count_u + degree_u + 1 (ignored when NULL).
 * @param knots_v like @p knots_u along v, or NULL.
 * @param knot_count_v length of @p knots_v (ignored when NULL).
 * @param control_points count_u * count_v * 3 finite coordinates.
 * @param weights NULL (polynomial) or count_u * count_v weights > 0 (NURBS).
 * @param out receives the new handle; untouched on failure. */
LINEA_API linea_status linea_bspline_create(int32_t degree_u, int32_t degree_v, int32_t count_u,
                                            int32_t count_v, const double* knots_u,
                                            size_t knot_count_u, const double* knots_v,
                                            size_t knot_count_v, const double* control_points,
                                            const double* weights, linea_bspline* out);

/** Creates a B-spline surface from a file in Linea's text format
 * (docs/bspline-format.md).
 * @param path file name (UTF-8).
 * @param out receives the new handle; untouched on failure. */
LINEA_API linea_status linea_bspline_create_from_file(const char* path, linea_bspline* out);

/** Writes the surface to a file chosen by extension: .bspline (Linea's text
 * format, bit-identical on reading back), .igs/.iges (IGES 5.3 entity 128),
 * or .obj/.ply/.off/.stl (a tessellation of @p samples by @p samples points).
 * @param surface the surface to write.
 * @param path output file name (UTF-8).
 * @param samples points per parameter direction of a tessellation (≥ 2);
 *        ignored for .bspline and IGES. */
LINEA_API linea_status linea_bspline_write_file(linea_bspline surface, const char* path,
                                                int32_t samples);

/** Creates an independent deep copy of @p surface.
 * @param surface the surface to copy.
 * @param out receives the new handle; untouched on failure. */
LINEA_API linea_status linea_bspline_clone(linea_bspline surface, linea_bspline* out);

/** Releases a B-spline surface. NULL is a no-op.
 * @param surface the surface. */
LINEA_API void linea_bspline_release(linea_bspline surface);

/** Degrees and control net size of the surface.
 * @param surface the surface.
 * @param degree_u receives the degree along u, or NULL.
 * @param degree_v receives the degree along v, or NULL.
 * @param count_u receives the control points along u, or NULL.
 * @param count_v receives the control points along v, or NULL. */
LINEA_API linea_status linea_bspline_get_counts(linea_bspline surface, int32_t* degree_u,
                                                int32_t* degree_v, int32_t* count_u,
                                                int32_t* count_v);

/** Copies the control points (3 doubles each, point (i, j) at i * count_v + j).
 * @param surface the surface.
 * @param points receives the coordinates.
 * @param capacity number of points @p points holds (≥ count_u * count_v). */
LINEA_API linea_status linea_bspline_control_points(linea_bspline surface, double* points,
                                                    size_t capacity);

/** Evaluates the surface at (u, v) inside its parameter domain. Nothing is
 * written on failure (e.g. ::LINEA_ERROR_OUT_OF_RANGE outside the domain, or
 * ::LINEA_ERROR_INVALID_ARGUMENT where a normal is asked for but the tangent
 * plane is degenerate).
 * @param surface the surface.
 * @param u, v the parameter.
 * @param position 3 doubles, required.
 * @param du, dv 3 doubles each, or NULL: first partial derivatives.
 * @param normal 3 doubles or NULL: the unit normal du × dv / |du × dv|.
 * @param gaussian NULL or receives the Gaussian curvature K.
 * @param mean NULL or receives the mean curvature H (positive where the
 *        surface bends towards the normal). */
LINEA_API linea_status linea_bspline_evaluate(linea_bspline surface, double u, double v,
                                              double* position, double* du, double* dv,
                                              double* normal, double* gaussian, double* mean);

/** How constraint points are spread along a line. */
typedef enum linea_charline_law {
  LINEA_CHARLINE_LAW_UNIFORM = 0,    /**< Uniform in the polyline's vertex parameter. */
  LINEA_CHARLINE_LAW_ARC_LENGTH = 1, /**< Uniform in arc length (default). */
  LINEA_CHARLINE_LAW_CURVATURE = 2   /**< Denser where the polyline turns more. */
} linea_charline_law;

/** Which lines also impose tangency. */
typedef enum linea_charline_tangency {
  LINEA_CHARLINE_TANGENCY_NONE = 0,     /**< Positions only (default). */
  LINEA_CHARLINE_TANGENCY_TARGET = 1,   /**< The target line's tangent lies in the tangent plane. */
  LINEA_CHARLINE_TANGENCY_LIMITING = 2, /**< The limiting line keeps the original tangent plane. */
  LINEA_CHARLINE_TANGENCY_BOTH = 3      /**< Both of the above. */
} linea_charline_tangency;

/** Why the adaptive loop of a character line stopped. */
typedef enum linea_charline_stop {
  LINEA_CHARLINE_STOP_SUCCESS = 0,     /**< Every line within the adaptive epsilon. */
  LINEA_CHARLINE_STOP_NO_PROGRESS = 1, /**< A step did not reduce the deviation, or could not be taken. */
  LINEA_CHARLINE_STOP_MAX_STEPS = 2    /**< The step budget ran out first. */
} linea_charline_stop;

/** One more target line of a character line (linea_charline_params::extra_targets):
 * the same meaning as linea_charline_params' target and initial. This struct
 * is used in arrays and does not grow; later per-line settings get a new struct. */
typedef struct linea_charline_target {
  const double* points;  /**< Target polyline (open): count by 3 coordinates. */
  size_t count;          /**< Points of the target polyline (≥ 2). */
  const double* initial; /**< NULL (the target is projected onto the surface) or the
                              surface line moved onto the target, initial_count by 3. */
  size_t initial_count;  /**< Points of the initial polyline (≥ 2, or 0 when NULL). */
} linea_charline_target;

/** One more limiting line of a character line (linea_charline_params::extra_limiting):
 * the same meaning as linea_charline_params' limiting. This struct is used in
 * arrays and does not grow; later per-line settings get a new struct. */
typedef struct linea_charline_limiting {
  const double* points;  /**< Limiting polyline: closed, its last point repeats the first;
                              count by 3 coordinates. */
  size_t count;          /**< Points of the limiting polyline (≥ 4 with the repeat). */
} linea_charline_limiting;

/** A character line; fill with linea_charline_params_init(). The arrays are
 * borrowed for the duration of the call. A struct from an older, smaller
 * header is accepted: the members it lacks keep their defaults.
 *
 * Several target lines are met at once: @c target (with @c initial) is the
 * first, @c extra_targets the others, in order. The distribution, count,
 * tangency, sliding and twist settings apply to every target line.
 *
 * Several limiting lines bound the area together: @c limiting is the first,
 * @c extra_limiting the others. The deformation area is the region inside an
 * odd number of them (even-odd rule): a line inside another cuts a hole (an
 * annulus), disjoint lines bound separate areas. Every target line must lie
 * in the area; every limiting line's points stay on the original surface
 * (with its tangent plane for ::LINEA_CHARLINE_TANGENCY_LIMITING or _BOTH),
 * limiting_points on each. */
typedef struct linea_charline_params {
  size_t struct_size;               /**< sizeof(linea_charline_params), set by init. */
  const double* target;             /**< Target polyline (open): target_count by 3 coordinates. */
  size_t target_count;              /**< Points of the target polyline (≥ 2). */
  const double* initial;            /**< NULL (default: the target is projected onto the surface)
                                         or the surface line moved onto the target, initial_count by 3. */
  size_t initial_count;             /**< Points of the initial polyline (0 when NULL). */
  const double* limiting;           /**< Limiting polyline: closed, i.e. its last point repeats
                                         the first; limiting_count by 3 coordinates. */
  size_t limiting_count;            /**< Points of the limiting polyline (≥ 4 with the repeat). */
  linea_charline_law law;           /**< Distribution law of both lines (default arc length). */
  int32_t target_points;            /**< Constraint points on each target (default 8, ≥ 2; not
                                         used when target_accuracy > 0). */
  int32_t limiting_points;          /**< Constraint points on the limiting line (default 30, ≥ 3). */
  linea_charline_tangency tangency; /**< Default ::LINEA_CHARLINE_TANGENCY_NONE. */
  double relaxation;                /**< No tangency on this fraction of the target's points at
                                         each end, in [0, 0.5) (default 0). */
  double adaptive_epsilon;          /**< Largest relative deviation the adaptive loop aims for;
                                         0 turns the loop off (default 1e-4). */
  int32_t max_steps;                /**< Adaptive insertion steps at most (default 20, ≥ 0). */
  int32_t knots_auto;               /**< Non-zero (default): insert knots in the area when it has
                                         too few control points. */
  const linea_charline_target* extra_targets; /**< NULL (default) or extra_target_count more
                                         target lines, met together with @c target. */
  size_t extra_target_count;        /**< Lines in extra_targets (0 when NULL, at most 1000). */
  int32_t sliding;                  /**< Zero (default): fixed parametric points, each target point
                                         goes to the surface point the initial line (or the
                                         projection) pairs it with. Non-zero: sliding points, the
                                         surface only has to pass through every target point,
                                         anywhere near its starting surface point (usually a
                                         smaller change); solved again with re-projected points
                                         until the targets lie on the surface. */
  double target_accuracy;           /**< 0 (default): target_points points on each target. > 0:
                                         the count follows from this accuracy instead: intervals
                                         are bisected (in the law's measure) until the chord
                                         between consecutive points is within target_accuracy x
                                         the control net's diagonal of the target. Finite, ≥ 0. */
  double twist_start;               /**< Tangent-plane evolution law: the angle, in degrees in
                                         (-90, 90), by which the tangency plane at each target's
                                         first point turns about the target's tangent (default 0;
                                         positive leans the normal towards tangent x normal). */
  double twist_end;                 /**< The same at the last point, linear in arc length between
                                         (default 0). A non-zero angle needs
                                         ::LINEA_CHARLINE_TANGENCY_TARGET or _BOTH. */
  const linea_charline_limiting* extra_limiting; /**< NULL (default) or extra_limiting_count
                                         more limiting lines, bounding the area together with
                                         @c limiting (even-odd rule). */
  size_t extra_limiting_count;      /**< Lines in extra_limiting (0 when NULL, at most 1000). */
} linea_charline_params;

/** Fills @p params with defaults and sets struct_size.
 * @param params the struct to fill. */
LINEA_API linea_status linea_charline_params_init(linea_charline_params* params);

/** One line of a linea_charline_report (linea_charline_report::lines). */
typedef struct linea_charline_line_report {
  double relative_deviation;    /**< Largest distance of the line to the deformed surface,
                                     relative to the control net's diagonal. */
  int32_t position_constraints; /**< Position constraints on the line (a sliding point's
                                     "passes through" counts as one), the adaptive ones included. */
  int32_t tangency_constraints; /**< Tangency constraints on the line. */
} linea_charline_line_report;

/** The quality report of linea_bspline_apply_character_line(). */
typedef struct linea_charline_report {
  size_t struct_size;                   /**< sizeof(linea_charline_report): set it before the call. */
  double target_relative_deviation;     /**< Largest distance of a target line to the surface,
                                             relative to the control net's diagonal: the
                                             largest over all target lines. */
  double limiting_relative_deviation;   /**< The same for the limiting lines (the largest). */
  int32_t target_constraints;           /**< Constraints (positions and tangencies) of all the
                                             target lines together. */
  int32_t limiting_constraints;         /**< Constraints of all the limiting lines together. */
  int32_t iterations;                   /**< Solver iterations over all solves. */
  int32_t knots_added;                  /**< Knots inserted in the area. */
  int32_t free_nodes;                   /**< Control points free to move. */
  double gaussian_min;                  /**< Smallest Gaussian curvature over the area. */
  double gaussian_max;                  /**< Largest Gaussian curvature over the area. */
  double solve_ms;                      /**< Wall time of the whole call, in milliseconds. */
  int32_t stop_reason;                  /**< A ::linea_charline_stop value. */
  int32_t line_count;                   /**< Lines reported: the target lines, then the limiting lines. */
  linea_charline_line_report* lines;    /**< Set before the call (kept by it): NULL, or receives
                                             line_count entries, the target lines in order
                                             (target, then extra_targets), then the limiting
                                             lines in order (limiting, then extra_limiting). */
  size_t line_capacity;                 /**< Set before the call: entries @c lines holds (at least
                                             1 + extra_target_count + 1 + extra_limiting_count,
                                             else ::LINEA_ERROR_BUFFER_TOO_SMALL and nothing
                                             changes). */
} linea_charline_report;

/** Deforms the surface so that it contains the target lines while the area
 * outside the limiting line stays as it is. On success the handle holds the
 * deformed surface (with more control points when knots were inserted) and
 * the line is appended to the surface's history with all its parameters
 * (see "Feature model of B-spline surfaces"); on failure nothing changes.
 * @param surface the surface to deform.
 * @param params the character line, initialised by linea_charline_params_init().
 * @param report NULL, or receives the report (set its struct_size first). */
LINEA_API linea_status linea_bspline_apply_character_line(linea_bspline surface,
                                                          const linea_charline_params* params,
                                                          linea_charline_report* report);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Character lines on subdivision surfaces
 * The same curve-driven deformation on the limit surface of a Catmull-Clark
 * control mesh: the bar network is the control mesh's edges, the
 * constraints sit on the limit surface through OpenSubdiv's limit stencils.
 * @{ */

/** Deforms the control mesh so that its limit surface contains the target
 * lines while the limit surface outside the limiting lines stays as it is.
 * Only control-vertex positions change: vertex and face indices, creases
 * and holes stay, so a host can update its positions in place. The change
 * is recorded in the surface's history as one ::LINEA_HISTORY_CHARACTER_LINE
 * entry with the params (the first edit starts it): one undo step, editable
 * with linea_surface_feature_set_charline_params(), solved again at every
 * regeneration. The refined levels are kept and updated where the moved
 * vertices reach. The params are those of the B-spline call but
 * sliding, twist_start/twist_end and target_accuracy, refused with
 * ::LINEA_ERROR_UNSUPPORTED like a scheme other than Catmull-Clark; knots
 * are never inserted (knots_added is 0). On failure nothing changes.
 * @param surface the Catmull-Clark surface to deform.
 * @param params the character line, initialised by linea_charline_params_init().
 * @param report NULL, or receives the report (zero it, then set struct_size). */
LINEA_API linea_status linea_surface_apply_character_line(linea_surface surface,
                                                          const linea_charline_params* params,
                                                          linea_charline_report* report);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name B-spline surface analysis and pictures
 * Exact curvature and light-line fields of B-spline surfaces (from their
 * derivatives, not from a tessellation), light lines as polylines, and
 * headless pictures. Grids of samples_u by samples_v samples are uniform
 * over the parameter domain, ends included: sample (a, b), a along u and b
 * along v, is at index a * samples_v + b. @{ */

/** Principal curvatures and directions at (u, v), with the sign convention
 * of linea_bspline_evaluate(): normal curvatures are positive where the
 * surface bends towards the normal du × dv / |du × dv|, k1 ≥ k2. Where the
 * tangent plane is degenerate the call fails with
 * ::LINEA_ERROR_INVALID_ARGUMENT. Nothing is written on failure.
 * @param surface the surface.
 * @param u, v the parameter, inside the domain.
 * @param k1 NULL or receives the larger principal curvature.
 * @param k2 NULL or receives the smaller principal curvature.
 * @param direction1 NULL or 3 doubles: receives the unit tangent of k1.
 * @param direction2 NULL or 3 doubles: receives the unit tangent of k2
 *        (at least one of the four outputs is required). */
LINEA_API linea_status linea_bspline_curvature(linea_bspline surface, double u, double v,
                                               double* k1, double* k2, double* direction1,
                                               double* direction2);

/** Values of a field on a samples_u by samples_v grid of (u, v). Where the
 * tangent plane is degenerate (a pole) the normal is the limit of its
 * neighbours' and curvatures are 0. ::LINEA_FIELD_DEVIATION is refused.
 * Nothing is written on failure.
 * @param surface the surface.
 * @param options the field, initialised by linea_field_options_init().
 * @param samples_u grid samples along u, 2..4096.
 * @param samples_v grid samples along v, 2..4096.
 * @param values receives samples_u * samples_v doubles.
 * @param capacity number of doubles @p values holds. */
LINEA_API linea_status linea_bspline_field_values(linea_bspline surface,
                                                  const linea_field_options* options,
                                                  int32_t samples_u, int32_t samples_v,
                                                  double* values, size_t capacity);

/** Light lines of a field on a B-spline surface: the level set field =
 * @p value marched over the quads of a samples by samples grid of exact
 * surface points and field values. Two calls and outputs as
 * linea_surface_light_lines().
 * @param surface the surface.
 * @param options the field, initialised by linea_field_options_init().
 * @param samples grid samples per parameter direction, 2..4096.
 * @param value the level of the field, finite.
 * @param point_count receives the total number of points, required.
 * @param line_count receives the number of polylines, required.
 * @param points NULL, or receives the points of every polyline one after the other.
 * @param point_capacity number of points @p points holds.
 * @param line_sizes NULL, or receives the number of points of each polyline.
 * @param closed NULL, or receives 1 for a closed polyline, else 0.
 * @param line_capacity number of polylines @p line_sizes and @p closed each hold. */
LINEA_API linea_status linea_bspline_light_lines(linea_bspline surface,
                                                 const linea_field_options* options,
                                                 int32_t samples, double value,
                                                 size_t* point_count, size_t* line_count,
                                                 double* points, size_t point_capacity,
                                                 int32_t* line_sizes, int32_t* closed,
                                                 size_t line_capacity);

/** Statistics of a field over the parameter rectangle [u0, u1] × [v0, v1]
 * (inside the domain, u0 ≤ u1, v0 ≤ v1), sampled on a uniform grid of
 * samples by samples points of the rectangle, ends included.
 * Nothing is written on failure.
 * @param surface the surface.
 * @param options the field, initialised by linea_field_options_init().
 * @param u0, u1 the u range.
 * @param v0, v1 the v range.
 * @param samples grid samples per direction of the rectangle, 2..4096.
 * @param statistics receives the summary (set its struct_size first). */
LINEA_API linea_status linea_bspline_field_statistics(linea_bspline surface,
                                                      const linea_field_options* options,
                                                      double u0, double u1, double v0, double v1,
                                                      int32_t samples,
                                                      linea_field_statistics* statistics);

/** Renders the surface headless and writes a PNG file, like
 * linea_surface_render_png(): drawn as the quads of a samples by samples
 * grid of exact points and normals, with exact field values at the grid
 * points; options->level is ignored, options->wireframe draws the control
 * net, and ::LINEA_FIELD_DEVIATION is refused. A failed call writes no file.
 * @param surface the surface to draw.
 * @param options NULL for defaults, else initialised by linea_render_options_init().
 * @param samples grid samples per parameter direction, 2..4096.
 * @param path output file name (UTF-8), e.g. "surface.png". */
LINEA_API linea_status linea_bspline_render_png(linea_bspline surface,
                                                const linea_render_options* options,
                                                int32_t samples, const char* path);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Feature model
 * A surface keeps the ordered history of what was done to it: sweep
 * features (linea_surface_insert_sweep() and the pattern calls record one
 * entry per member), character lines (linea_surface_apply_character_line(),
 * one entry each, solved again at every regeneration), direct control-point
 * moves (linea_surface_move_vertex()) and crease edits made after the first
 * of those. Entries are numbered
 * from 0 in history order. Any entry can be edited, suppressed, deleted or
 * moved; the surface then regenerates from the first affected entry on:
 * an entry that no longer fits is ::LINEA_ENTRY_FAILED with diagnostics,
 * never half applied. Every change keeps the refined levels, updated where
 * it reached them (docs/feature-model.md, "Refined levels"). Every change can be
 * undone and redone without limit. A parameter edit that keeps a feature's
 * shape and that no later entry reads, a change of the last entry alone
 * (undoing or redoing its insertion, suppressing or deleting it) and the
 * undo and redo of both are done in place, in the size of the change, with
 * the result a regeneration would give. Selections are kept as persistent
 * vertex ids, so an earlier edit that renumbers the control mesh does not
 * move them. docs/feature-model.md describes the semantics and the model
 * file. @{ */

/** What a history entry is. */
typedef enum linea_history_kind {
  LINEA_HISTORY_SWEEP = 0,       /**< A sweep-like feature (rib, groove, ...). */
  LINEA_HISTORY_VERTEX_MOVE = 1, /**< A control point moved by hand. */
  LINEA_HISTORY_CREASE = 2,      /**< An edge or corner sharpness set. */
  LINEA_HISTORY_CHARACTER_LINE = 3 /**< A character line (on a B-spline or a subdivision surface). */
} linea_history_kind;

/** The state of a history entry after the last regeneration. */
typedef enum linea_entry_state {
  LINEA_ENTRY_ACTIVE = 0,     /**< Applied. */
  LINEA_ENTRY_SUPPRESSED = 1, /**< Switched off by the user; kept in the history. */
  LINEA_ENTRY_FAILED = 2      /**< Does not fit the surface any more; skipped, see its diagnostics. */
} linea_entry_state;

/** One history entry; set struct_size before the call. */
typedef struct linea_feature_info {
  size_t struct_size;                /**< sizeof(linea_feature_info): set it before the call. */
  int32_t id;                        /**< Stable id of the entry (unique in its surface, kept in model files). */
  linea_history_kind kind;           /**< Sweep, control-point move or crease. */
  linea_feature_class feature_class; /**< The class of a sweep (::LINEA_FEATURE_RIB otherwise). */
  linea_entry_state state;           /**< Active, suppressed or failed. */
  size_t diagnostic_count;           /**< Why a failed entry failed (0 otherwise). */
  size_t vertex_count;               /**< Vertices the entry names (directrix, moved vertex, crease ends). */
  size_t added_vertex_count;         /**< Control vertices its edit added. */
  size_t removed_vertex_count;       /**< Control vertices its edit removed. */
  size_t added_face_count;           /**< Faces its edit added. */
  size_t removed_face_count;         /**< Faces its edit removed. */
  double position[3];                /**< A control-point move: where the vertex goes. */
  double sharpness;                  /**< A crease: the sharpness set. */
} linea_feature_info;

/** Number of entries in the history of @p surface.
 * @param surface the surface.
 * @param count receives the number (0 for a surface nobody edited). */
LINEA_API linea_status linea_surface_feature_count(linea_surface surface, size_t* count);

/** Describes history entry @p index.
 * @param surface the surface.
 * @param index 0 to count − 1.
 * @param info receives the description (set its struct_size first). */
LINEA_API linea_status linea_surface_feature_info(linea_surface surface, size_t index,
                                                  linea_feature_info* info);

/** The vertices entry @p index names, as control-vertex indices of the mesh
 * just before the entry (-1 for a vertex that no longer exists): a sweep's
 * directrix, a moved vertex, a crease's one or two vertices.
 * @param surface the surface.
 * @param index 0 to count − 1.
 * @param vertices receives vertex_count indices (see linea_feature_info).
 * @param capacity number of indices @p vertices holds. */
LINEA_API linea_status linea_surface_feature_vertices(linea_surface surface, size_t index,
                                                      int32_t* vertices, size_t capacity);

/** The parameters of sweep entry @p index, ready to change and pass to
 * linea_surface_feature_set_params(). Its arrays point into storage owned
 * by the surface, valid until the next call with this surface; the directrix
 * is given as indices of the mesh just before the entry (-1 for a vertex
 * that no longer exists).
 * @param surface the surface.
 * @param index a sweep entry.
 * @param params receives the parameters (need not be initialised). */
LINEA_API linea_status linea_surface_feature_params(linea_surface surface, size_t index,
                                                    linea_sweep_params* params);

/** The diagnostics of entry @p index (empty unless it failed).
 * @param surface the surface.
 * @param index 0 to count − 1.
 * @param diagnostics receives a new list. */
LINEA_API linea_status linea_surface_feature_diagnostics(linea_surface surface, size_t index,
                                                         linea_diagnostics* diagnostics);

/** Replaces the parameters of sweep entry @p index and regenerates. The
 * directrix is read as indices of the mesh just before the entry. When the
 * edited feature itself does not fit, the call returns
 * ::LINEA_ERROR_INVALID_ARGUMENT and changes nothing; later entries that no
 * longer fit are marked failed.
 * @param surface the surface.
 * @param index a sweep entry.
 * @param params the new parameters.
 * @param diagnostics NULL, or receives the edited feature's failures (empty on success). */
LINEA_API linea_status linea_surface_feature_set_params(linea_surface surface, size_t index,
                                                        const linea_sweep_params* params,
                                                        linea_diagnostics* diagnostics);

/** The parameters of character-line entry @p index (kind
 * ::LINEA_HISTORY_CHARACTER_LINE, made by linea_surface_apply_character_line()),
 * as they were given, ready to change and pass to
 * linea_surface_feature_set_charline_params(). Its arrays (target, initial,
 * limiting, extra_targets, extra_limiting and theirs) point into storage
 * owned by the surface, valid until the next call with this surface.
 * @param surface the surface.
 * @param index a character-line entry.
 * @param params receives the parameters (need not be initialised). */
LINEA_API linea_status linea_surface_feature_charline_params(linea_surface surface, size_t index,
                                                             linea_charline_params* params);

/** Replaces the parameters of character-line entry @p index and
 * regenerates from it: the line is solved again on the surface as it stands
 * just before the entry. When the edited line itself does not fit, the call
 * returns ::LINEA_ERROR_INVALID_ARGUMENT with its failure as the message and
 * changes nothing; later entries that no longer fit are marked failed.
 * @param surface the surface.
 * @param index a character-line entry.
 * @param params the new parameters, initialised by linea_charline_params_init().
 * @param report NULL, or receives the edited line's report (set its struct_size first).
 * @param diagnostics NULL, or receives the edited line's failures (empty on success). */
LINEA_API linea_status linea_surface_feature_set_charline_params(linea_surface surface, size_t index,
                                                                 const linea_charline_params* params,
                                                                 linea_charline_report* report,
                                                                 linea_diagnostics* diagnostics);

/** Suppresses (non-zero) or restores (0) entry @p index and regenerates.
 * @param surface the surface.
 * @param index 0 to count − 1.
 * @param suppressed non-zero to suppress. */
LINEA_API linea_status linea_surface_feature_suppress(linea_surface surface, size_t index,
                                                      int32_t suppressed);

/** Deletes entry @p index from the history and regenerates.
 * @param surface the surface.
 * @param index 0 to count − 1. */
LINEA_API linea_status linea_surface_feature_delete(linea_surface surface, size_t index);

/** Moves entry @p from to position @p to of the history and regenerates.
 * Refused (::LINEA_ERROR_INVALID_ARGUMENT, nothing changed) when an entry
 * that is active now would fail.
 * @param surface the surface.
 * @param from the entry's position now.
 * @param to its position afterwards. */
LINEA_API linea_status linea_surface_feature_move(linea_surface surface, size_t from, size_t to);

/** Moves control vertex @p vertex to @p position, recorded in the history.
 * Indices do not change; the refined levels are kept and updated where it moved.
 * @param surface the surface.
 * @param vertex a control-vertex index.
 * @param position 3 finite coordinates. */
LINEA_API linea_status linea_surface_move_vertex(linea_surface surface, int32_t vertex,
                                                 const double* position);

/** Undoes the last history change (insert, edit, suppress, delete, move,
 * control-point move, crease). ::LINEA_ERROR_OUT_OF_RANGE when there is none.
 * @param surface the surface. */
LINEA_API linea_status linea_surface_undo(linea_surface surface);

/** Redoes the last undone change. ::LINEA_ERROR_OUT_OF_RANGE when there is none.
 * @param surface the surface. */
LINEA_API linea_status linea_surface_redo(linea_surface surface);

/** How many changes can be undone and redone.
 * @param surface the surface.
 * @param undo_count receives the undo depth, or NULL.
 * @param redo_count receives the redo depth, or NULL. */
LINEA_API linea_status linea_surface_undo_count(linea_surface surface, size_t* undo_count,
                                                size_t* redo_count);

/** Writes the model file of @p surface: its base mesh and history as JSON
 * (docs/feature-model.md). The undo history is not saved.
 * @param surface the surface.
 * @param path output file name (UTF-8). */
LINEA_API linea_status linea_surface_save_model(linea_surface surface, const char* path);

/** Creates a surface from a model file, regenerating its history. A
 * malformed field gives ::LINEA_ERROR_PARSE naming it, another format
 * version ::LINEA_ERROR_UNSUPPORTED; on failure nothing is created.
 * @param path model file name (UTF-8).
 * @param out receives the new handle; untouched on failure. */
LINEA_API linea_status linea_surface_create_from_model(const char* path, linea_surface* out);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Feature model of B-spline surfaces
 * A B-spline surface keeps the ordered history of what was done to it:
 * character lines (linea_bspline_apply_character_line(), kind
 * ::LINEA_HISTORY_CHARACTER_LINE) and direct control-point moves
 * (linea_bspline_move_control_point(), kind ::LINEA_HISTORY_VERTEX_MOVE).
 * Recording starts at the first of those; the surface as it was then is the
 * base. Entries are numbered from 0 in history order. Any entry can be
 * edited, suppressed, deleted or moved: the surface goes back to its state
 * before the first affected entry (each entry keeps what it changed: the
 * control points it moved, or the old knots and net when it inserted knots)
 * and applies the entries from there on again, re-validating each: one that
 * no longer fits is marked ::LINEA_ENTRY_FAILED with its diagnostics and
 * skipped. Every change can be undone and redone without limit. The calls
 * mirror those of the surface feature model; docs/feature-model.md
 * describes the semantics and the model file. @{ */

/** Number of entries in the history of @p surface.
 * @param surface the B-spline surface.
 * @param count receives the number (0 for a surface nobody changed). */
LINEA_API linea_status linea_bspline_feature_count(linea_bspline surface, size_t* count);

/** Describes history entry @p index: its id, kind, state and diagnostic
 * count; for a control-point move vertex_count is 1 and position is where
 * the point goes; for a character line added_vertex_count is the number of
 * control points its knot insertion added (0 when none).
 * @param surface the B-spline surface.
 * @param index 0 to count − 1.
 * @param info receives the description (set its struct_size first). */
LINEA_API linea_status linea_bspline_feature_info(linea_bspline surface, size_t index,
                                                  linea_feature_info* info);

/** The control point a control-point move entry moves: its (i, j) in the
 * net just before the entry, as the history now stands. The entry names
 * its point by the point's knot windows, so a knot insertion before it
 * renumbers (i, j) but keeps the point; a failed entry gives the (i, j) it
 * last had (docs/feature-model.md).
 * @param surface the B-spline surface.
 * @param index a control-point move entry.
 * @param i receives the index along u.
 * @param j receives the index along v. */
LINEA_API linea_status linea_bspline_feature_control_point(linea_bspline surface, size_t index,
                                                           int32_t* i, int32_t* j);

/** The parameters of character-line entry @p index, ready to change and
 * pass to linea_bspline_feature_set_params(). Its arrays (target, initial,
 * limiting, extra_targets, extra_limiting and theirs) point into storage
 * owned by the surface, valid until the next call with this surface.
 * @param surface the B-spline surface.
 * @param index a character-line entry.
 * @param params receives the parameters (need not be initialised). */
LINEA_API linea_status linea_bspline_feature_params(linea_bspline surface, size_t index,
                                                    linea_charline_params* params);

/** The diagnostics of entry @p index (empty unless it failed).
 * @param surface the B-spline surface.
 * @param index 0 to count − 1.
 * @param diagnostics receives a new list. */
LINEA_API linea_status linea_bspline_feature_diagnostics(linea_bspline surface, size_t index,
                                                         linea_diagnostics* diagnostics);

/** Replaces the parameters of character-line entry @p index and
 * regenerates from it. When the edited line itself does not fit, the call
 * returns ::LINEA_ERROR_INVALID_ARGUMENT with its failure as the message and
 * changes nothing; later entries that no longer fit are marked failed.
 * @param surface the B-spline surface.
 * @param index a character-line entry.
 * @param params the new parameters, initialised by linea_charline_params_init().
 * @param report NULL, or receives the edited line's report (set its struct_size first).
 * @param diagnostics NULL, or receives the edited line's failures (empty on success). */
LINEA_API linea_status linea_bspline_feature_set_params(linea_bspline surface, size_t index,
                                                        const linea_charline_params* params,
                                                        linea_charline_report* report,
                                                        linea_diagnostics* diagnostics);

/** Suppresses (non-zero) or restores (0) entry @p index and regenerates.
 * @param surface the B-spline surface.
 * @param index 0 to count − 1.
 * @param suppressed non-zero to suppress. */
LINEA_API linea_status linea_bspline_feature_suppress(linea_bspline surface, size_t index,
                                                      int32_t suppressed);

/** Deletes entry @p index from the history and regenerates.
 * @param surface the B-spline surface.
 * @param index 0 to count − 1. */
LINEA_API linea_status linea_bspline_feature_delete(linea_bspline surface, size_t index);

/** Moves entry @p from to position @p to of the history and regenerates.
 * Refused (::LINEA_ERROR_INVALID_ARGUMENT, nothing changed) when an entry
 * that is active now would fail.
 * @param surface the B-spline surface.
 * @param from the entry's position now.
 * @param to its position afterwards. */
LINEA_API linea_status linea_bspline_feature_move(linea_bspline surface, size_t from, size_t to);

/** Moves control point (i, j) to @p position, recorded in the history
 * (by the point's knot windows, which later knot insertions keep).
 * @param surface the B-spline surface.
 * @param i index along u, 0 to count_u − 1.
 * @param j index along v, 0 to count_v − 1.
 * @param position 3 finite coordinates. */
LINEA_API linea_status linea_bspline_move_control_point(linea_bspline surface, int32_t i,
                                                        int32_t j, const double* position);

/** Undoes the last history change (character line, edit, suppress, delete,
 * move, control-point move). ::LINEA_ERROR_OUT_OF_RANGE when there is none.
 * @param surface the B-spline surface. */
LINEA_API linea_status linea_bspline_undo(linea_bspline surface);

/** Redoes the last undone change. ::LINEA_ERROR_OUT_OF_RANGE when there is none.
 * @param surface the B-spline surface. */
LINEA_API linea_status linea_bspline_redo(linea_bspline surface);

/** How many changes can be undone and redone.
 * @param surface the B-spline surface.
 * @param undo_count receives the undo depth, or NULL.
 * @param redo_count receives the redo depth, or NULL. */
LINEA_API linea_status linea_bspline_undo_count(linea_bspline surface, size_t* undo_count,
                                                size_t* redo_count);

/** Writes the model file of @p surface: its base surface and history as
 * JSON (docs/feature-model.md). The undo history is not saved.
 * @param surface the B-spline surface.
 * @param path output file name (UTF-8). */
LINEA_API linea_status linea_bspline_save_model(linea_bspline surface, const char* path);

/** Creates a B-spline surface from a model file, regenerating its history.
 * A malformed field gives ::LINEA_ERROR_PARSE naming it, another format
 * version ::LINEA_ERROR_UNSUPPORTED; on failure nothing is created.
 * @param path model file name (UTF-8).
 * @param out receives the new handle; untouched on failure. */
LINEA_API linea_status linea_bspline_create_from_model(const char* path, linea_bspline* out);
/** @} */

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* LINEA_LINEA_H */
