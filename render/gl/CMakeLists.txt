# The off-screen GL context and the renderer.
#
# GL function loading. Every GL entry point is fetched at run time through the *context's own*
# GetProcAddress (OSMesaGetProcAddress or eglGetProcAddress) into a table owned by GlContext
# (render/gl/gl_functions.h); no code here calls a gl* symbol by name and nothing links libGL or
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
file(GLOB DKGRASP_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
                                                 ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(DKGRASP_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
dkgrasp_embed_files(OUTPUT ${DKGRASP_SHADER_CPP} SYMBOL kShaders FILES ${DKGRASP_SHADER_FILES})

# OSMesa first on the link line, should anything ever bind gl* symbols by name (it is the one
# library here that exports them).
set(DKGRASP_GL_LIBRARIES "")
if(DKGRASP_OSMESA_FOUND)
  list(APPEND DKGRASP_GL_LIBRARIES PkgConfig::DKGRASP_OSMESA)
else()
  message(STATUS "render: OSMesa disabled or not found; only the EGL backend is built")
endif()
list(APPEND DKGRASP_GL_LIBRARIES PkgConfig::DKGRASP_EGL)

dkgrasp_add_stage(dkgrasp_render_gl
  PUBLIC dkgrasp_render_scene dkgrasp_opencv
  PRIVATE ${DKGRASP_GL_LIBRARIES}
  PRECOMPILE ${DKGRASP_RENDER_PRECOMPILE})
target_sources(dkgrasp_render_gl PRIVATE ${DKGRASP_SHADER_CPP})
if(DKGRASP_OSMESA_FOUND)
  target_compile_definitions(dkgrasp_render_gl PRIVATE DKGRASP_HAVE_OSMESA=1)
endif()
