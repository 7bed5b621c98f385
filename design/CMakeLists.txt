# Minimal (wip-mpi): replaced at merge by the tune branch's design/CMakeLists.txt.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt")
  add_subdirectory(mpi)
endif()
