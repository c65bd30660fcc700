# render/: paints meshes, glyphs, text and images. Knows nothing of what the pictures mean.
#
# GL function loading. Every GL entry point is fetched at run time through the *context's own*
# GetProcAddress (OSMesaGetProcAddress or eglGetProcAddress) into a table owned by GlContext
# (render/gl_functions.h); no code here calls a gl* symbol by name and nothing links libGL or
# libOpenGL. Why not the alternatives:
#  - GL_GLEXT_PROTOTYPES against libOSMesa binds gl* at link time to whichever library comes
#    first; libGL (glvnd) ahead of libOSMesa makes glGetString return NULL, and on the EGL path the
#    same symbols would have to come from glvnd's libOpenGL instead, so one binary cannot serve
#    both backends, and OSMesa is gone from Mesa 25.1.
#  - libepoxy resolves gl* through glvnd's libGL/libEGL and knows nothing of OSMesa: with an
#    OSMesa context current, epoxy's glGetString returns NULL (tried with libepoxy 1.5.10).
# So the link line has libOSMesa (optional: found by pkg-config, absent on Mesa >= 25.1) and
# glvnd's libEGL, and our code binds nothing from them but their own API. That also makes us
# immune to what else is loaded: Debian's libopencv_core, for one, pulls in glvnd's libGLX.
include(EmbedFiles)

# OpenCV: the Debian -dev packages used here ship no CMake config and no opencv4.pc (those come
# with libopencv-dev, which pulls in Qt), so the modules are found by hand. videoio writes
# H.264 through FFmpeg (render/video_encoding.cpp).
find_path(DKGRASP_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(DKGRASP_OPENCV_LIBRARIES "")
foreach(module core imgproc imgcodecs videoio)
  find_library(DKGRASP_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  list(APPEND DKGRASP_OPENCV_LIBRARIES ${DKGRASP_OPENCV_${module}_LIBRARY})
endforeach()
if(NOT TARGET dkgrasp_opencv)
  add_library(dkgrasp_opencv INTERFACE IMPORTED)
  target_include_directories(dkgrasp_opencv SYSTEM INTERFACE ${DKGRASP_OPENCV_INCLUDE_DIR})
  target_link_libraries(dkgrasp_opencv INTERFACE ${DKGRASP_OPENCV_LIBRARIES})
endif()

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

file(GLOB DKGRASP_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
                                                 ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(DKGRASP_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
dkgrasp_embed_files(OUTPUT ${DKGRASP_SHADER_CPP} SYMBOL kShaders FILES ${DKGRASP_SHADER_FILES})

file(GLOB DKGRASP_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# OSMesa first on the link line, should anything ever bind gl* symbols by name (it is the one
# library here that exports them).
set(DKGRASP_GL_LIBRARIES "")
if(DKGRASP_OSMESA_FOUND)
  list(APPEND DKGRASP_GL_LIBRARIES PkgConfig::DKGRASP_OSMESA)
else()
  message(STATUS "render: OSMesa disabled or not found; only the EGL backend is built")
endif()
list(APPEND DKGRASP_GL_LIBRARIES PkgConfig::DKGRASP_EGL)

add_library(dkgrasp_render STATIC ${DKGRASP_RENDER_SOURCES} ${DKGRASP_SHADER_CPP})
target_include_directories(dkgrasp_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dkgrasp_render
  PUBLIC Eigen3::Eigen dkgrasp_opencv
  PRIVATE ${DKGRASP_GL_LIBRARIES} Freetype::Freetype PkgConfig::DKGRASP_WEBP dkgrasp_warnings)
dkgrasp_precompile(dkgrasp_render <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp> <string> <vector>)
if(DKGRASP_OSMESA_FOUND)
  target_compile_definitions(dkgrasp_render PRIVATE DKGRASP_HAVE_OSMESA=1)
endif()
