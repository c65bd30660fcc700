# Pictures without GL: text (FreeType), panels and sheets, colour bars, line plots, PNG files,
# and H.264 and animated WebP videos.
dkgrasp_add_stage(dkgrasp_render_image
  PUBLIC dkgrasp_render_scene dkgrasp_opencv
  PRIVATE Freetype::Freetype PkgConfig::DKGRASP_WEBP
  PRECOMPILE ${DKGRASP_RENDER_PRECOMPILE})
