# whirl::stability: operating points, linearization, eigen-solution, tracking, Campbell maps.
file(GLOB WHIRL_STABILITY_SOURCES CONFIGURE_DEPENDS *.cc)
add_library(whirl_stability ${WHIRL_STABILITY_SOURCES})
add_library(whirl::stability ALIAS whirl_stability)
target_include_directories(whirl_stability PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(whirl_stability PUBLIC whirl::core PRIVATE Spectra::Spectra whirl_suitesparse)
