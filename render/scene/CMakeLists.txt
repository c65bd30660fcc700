# What the renderer draws, as plain data: scenes of meshes and glyphs, glyph geometry, cameras
# and colour maps. No GL, so it is tested without a context.
dkgrasp_add_stage(dkgrasp_render_scene
  PUBLIC Eigen3::Eigen
  PRECOMPILE <Eigen/Core> <Eigen/Geometry> <string> <vector>)
