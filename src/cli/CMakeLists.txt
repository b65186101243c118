# The whirl executable, on the API of api/ (and its internal.h for the artifacts).
file(GLOB WHIRL_CLI_SOURCES CONFIGURE_DEPENDS *.cc)
add_executable(whirl ${WHIRL_CLI_SOURCES})
target_link_libraries(whirl PRIVATE whirl::api CLI11::CLI11)
target_compile_definitions(whirl PRIVATE WHIRL_VERSION="${PROJECT_VERSION}")
if(WHIRL_WITH_MPI)
  target_link_libraries(whirl PRIVATE MPI::MPI_CXX)
  target_compile_definitions(whirl PRIVATE WHIRL_WITH_MPI=1)
endif()
