# One static library per stage (ARCHITECTURE.md), linked into the one `coif` executable.
# Data flows one way: a stage depends only on the stages above it, listed in that order here.
set(COIF_STAGES core project head imaging sketch surfaces volume field growth styling io pipeline render fidelity session tools app cli CACHE INTERNAL "")
foreach(stage ${COIF_STAGES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
