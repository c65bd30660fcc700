# Pictures without GL: text (FreeType), panels and sheets, colour bars, line plots, PNG files,
# and H.264 and animated WebP videos.
dkgrasp_add_stage(dkgrasp_render_image
  PUBLIC dkgrasp_render_scene dkgrasp_opencv
  PRIVATE Freetype::Freetype PkgConfig::DKGRASP_WEBP PNG::PNG ${CMAKE_DL_LIBS}
  PRECOMPILE ${DKGRASP_RENDER_PRECOMPILE})

# OpenCV's videoio behind a C interface, loaded by video_module.cpp from where it is built.
add_library(dkgrasp_video_module MODULE video_module/h264_module.cpp)
target_include_directories(dkgrasp_video_module PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dkgrasp_video_module PRIVATE dkgrasp_opencv_codecs dkgrasp_warnings)
set_target_properties(dkgrasp_video_module PROPERTIES CXX_VISIBILITY_PRESET hidden)
set_source_files_properties(video_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "DKGRASP_VIDEO_MODULE_PATH=\"$<TARGET_FILE:dkgrasp_video_module>\"")
add_dependencies(dkgrasp_render_image dkgrasp_video_module)
