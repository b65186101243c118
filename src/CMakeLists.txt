# whirl::core: units, case files, rotor FE model, films, bearings, assembled model.
file(GLOB WHIRL_CORE_SOURCES CONFIGURE_DEPENDS
  units/*.cc parallel/*.cc io/*.cc rotor/*.cc film/*.cc bearing/*.cc model/*.cc)
add_library(whirl_core ${WHIRL_CORE_SOURCES})
add_library(whirl::core ALIAS whirl_core)
target_include_directories(whirl_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(whirl_core PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus whirl_suitesparse)
