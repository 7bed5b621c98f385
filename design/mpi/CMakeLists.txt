# MPI batch evaluation for stance-design (issue 12 §3). Only stance-design links this library,
# and so OpenMPI; the bedside binary `stance` never does.
# The project enables only C++: MPI's C API through the CXX component, without the deprecated
# MPI C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
if(NOT TARGET Pagmo::pagmo)
  find_package(pagmo REQUIRED)
endif()
# mpirun for the MPI tests and the benchmark's instructions (FindMPI sets MPIEXEC_EXECUTABLE).
find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)

add_library(stance_design_mpi STATIC
  mpi_bfe.cpp
  mpi_session.cpp
  mpi_wire.cpp)
target_link_libraries(stance_design_mpi PUBLIC Pagmo::pagmo MPI::MPI_CXX PRIVATE stance_warnings)
target_include_directories(stance_design_mpi PUBLIC ${PROJECT_SOURCE_DIR})
