# render/: paints meshes, glyphs, text and images. Knows nothing of what the pictures mean.
# Three stages: scene/ (what is drawn: scenes, glyphs, cameras, colour maps; no GL), image/
# (pictures without GL: text, layout, colour bars, plots, PNG and video files) and gl/ (the
# off-screen context and the renderer that draws a scene into an image).

# OpenCV: the Debian -dev packages used here ship no CMake config and no opencv4.pc (those come
# with libopencv-dev, which pulls in Qt), so the modules are found by hand. The binary links
# core and imgproc only: imgcodecs and videoio load GDAL, FFmpeg and GStreamer, 0.12-0.14 s at
# every process start. PNGs go through libpng (render/image/image_io.cpp) and H.264 through a
# module loaded on first use (render/image/video_module.h); tests decode with imgcodecs.
find_path(DKGRASP_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs videoio)
  find_library(DKGRASP_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
endforeach()
if(NOT TARGET dkgrasp_opencv)
  add_library(dkgrasp_opencv INTERFACE IMPORTED GLOBAL)
  target_include_directories(dkgrasp_opencv SYSTEM INTERFACE ${DKGRASP_OPENCV_INCLUDE_DIR})
  target_link_libraries(dkgrasp_opencv INTERFACE ${DKGRASP_OPENCV_core_LIBRARY}
                                                 ${DKGRASP_OPENCV_imgproc_LIBRARY})
  add_library(dkgrasp_opencv_codecs INTERFACE IMPORTED GLOBAL)
  target_link_libraries(dkgrasp_opencv_codecs INTERFACE dkgrasp_opencv
                        ${DKGRASP_OPENCV_imgcodecs_LIBRARY} ${DKGRASP_OPENCV_videoio_LIBRARY})
endif()
find_package(PNG REQUIRED)

find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DKGRASP_EGL REQUIRED IMPORTED_TARGET egl)
# Animated WebP: WebPAnimEncoder lives in libwebpmux, WebPAnimDecoder in libwebpdemux.
pkg_check_modules(DKGRASP_WEBP REQUIRED IMPORTED_TARGET libwebp libwebpmux libwebpdemux)
# Off builds the EGL backend alone, as on Mesa >= 25.1 where OSMesa no longer exists.
option(DKGRASP_RENDER_OSMESA "Build the OSMesa GL backend when OSMesa is found" ON)
if(DKGRASP_RENDER_OSMESA)
  pkg_check_modules(DKGRASP_OSMESA IMPORTED_TARGET osmesa)
endif()

set(DKGRASP_RENDER_PRECOMPILE <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp> <string> <vector>)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(gl)

# All of render/.
add_library(dkgrasp_render INTERFACE)
target_link_libraries(dkgrasp_render INTERFACE dkgrasp_render_scene dkgrasp_render_image
                                               dkgrasp_render_gl)
