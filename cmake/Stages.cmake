# One static library per stage folder (core/mesh, core/io, ..., app/commands): its .cpp files,
# and the folders beside it named in SUBDIRS (core/model/chart goes with core/model).
#   dkgrasp_add_stage(TARGET [SUBDIRS dir...] [PUBLIC lib...] [PRIVATE lib...]
#                     [PRECOMPILE header...])
# Includes are rooted at the repository (#include "core/model/implosion.h"). A stage links only
# the stages before it in the pipeline (docs/design.md), so a call backwards fails to link.
function(dkgrasp_add_stage target)
  cmake_parse_arguments(stage "" "" "SUBDIRS;PUBLIC;PRIVATE;PRECOMPILE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  foreach(dir IN LISTS stage_SUBDIRS)
    file(GLOB more CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${more})
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${stage_PUBLIC} PRIVATE ${stage_PRIVATE} dkgrasp_warnings)
  dkgrasp_precompile(${target} ${stage_PRECOMPILE})
endfunction()
