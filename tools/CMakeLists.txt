# Measuring tools, built only on request (cmake --build build --target stage_memory).
add_executable(stage_memory EXCLUDE_FROM_ALL stage_memory.cpp)
target_include_directories(stage_memory PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(stage_memory PRIVATE dkgrasp_pipeline dkgrasp_warnings)
