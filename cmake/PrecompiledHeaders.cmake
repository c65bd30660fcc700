# Precompiled headers for the heavy third-party headers: parsing CLI11 alone takes 8 s per file,
# nlohmann-json 2 s, Eigen, GoogleTest and OpenCV about 1.5 s each (GCC 12, -O3, this 2-core
# machine), and most files include several of them. Off with -DDKGRASP_PRECOMPILED_HEADERS=OFF,
# e.g. to check that every file includes what it uses.
option(DKGRASP_PRECOMPILED_HEADERS "Precompile Eigen, nlohmann-json, CLI11, GoogleTest, OpenCV" ON)

# dkgrasp_precompile(TARGET HEADER...): TARGET's files see HEADER... as if included first.
function(dkgrasp_precompile target)
  if(DKGRASP_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
