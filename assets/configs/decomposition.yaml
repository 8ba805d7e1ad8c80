# Convex decomposition of meshes that come without convex collision parts (objects from any mesh,
# the official YCB download). Read by grasp::sim::DecompositionParams (convex_decomposition.h);
# the method and the figures are in docs/objects.md ("Objects from any mesh").
#
# The decomposition is Bullet's HACD (libbullet-extras, libHACD-float64), run on a grid-clustered
# copy of the mesh; every part is the convex hull of the ORIGINAL vertices of its cluster's cells.
# Every value except cache_dir, min_extent_m and max_extent_m is part of the cache key: changing
# one makes every mesh decompose again once.
decomposition:
  grid_cells: 16            # [-] vertex-clustering cells along the mesh's longest bounding-box
                            # edge (4..256). Welds uv seams and simplifies: 16 brings a 16k-triangle
                            # YCB scan to 1-3k triangles (HACD: about 1-2 s); 24 takes ~3x longer.
                            # Parts overlap their neighbours by up to one cell (extent / grid_cells).
  max_concavity: 0.2        # [-] HACD stops merging two clusters when the merged one's concavity
                            # (deepest surface point below its hull) would exceed this fraction of
                            # the longest edge. Smaller: more, tighter parts.
  min_parts: 1              # [-] HACD merges down to at least this many parts.
  max_parts: 16             # [-] if HACD leaves more parts than this, it is rerun merging down to
                            # exactly this many (the concavity bound is then ignored).
  max_hull_vertices: 64     # [-] vertices of the hulls HACD builds while measuring concavity.
                            # (The final parts are hulls of the original vertices, not these.)
  max_part_vertices: 64     # [-] a final part's hull with more vertices is thinned to this many
                            # (its 6 axis extremes, then farthest-point sampling): Bullet's
                            # collision cost grows with hull vertices; CoACD's parts have ~18.
  compacity_weight: 0.1     # [-] HACD's alpha: weight of the perimeter^2 / area term in the merge
                            # cost (favours compact clusters). HACD's own default.
  volume_weight: 0.0        # [-] HACD's beta: weight of the volume term in the merge cost.
  connect_distance: 0.03    # [-] disconnected pieces of the mesh closer than this fraction of the
                            # longest edge are joined in HACD's graph (so they can merge).
  add_extra_distance_points: false  # HACD: sample extra points inside clusters for the concavity
                                    # test (slower, tighter parts on thin shells).
  add_face_points: false            # HACD: add triangle centres to the concavity test.
  min_extent_m: 0.005       # [m] a mesh (after its scale) whose longest bounding-box edge is
  max_extent_m: 2.0         # [m] outside [min, max] is rejected: a unit error (mm read as m) or a
                            # wrong scale. The hand opens 0.14 m; 2 m leaves room for scenery.
  cache_dir: ""             # where decomposed parts are cached, one file per (mesh bytes, the
                            # parameters above) FNV-1a 64 hash; "" = $XDG_CACHE_HOME/grasp/
                            # decomposition, else $HOME/.cache/grasp/decomposition. A relative path
                            # is relative to this file's folder.
