# whirl::api (exported as whirl::whirl): the public C++ API of include/whirl/ over the core,
# stability and transient libraries; the CLI and the Python module are its users.
file(GLOB WHIRL_API_SOURCES CONFIGURE_DEPENDS *.cc)
add_library(whirl_api ${WHIRL_API_SOURCES})
add_library(whirl::api ALIAS whirl_api)
set_target_properties(whirl_api PROPERTIES EXPORT_NAME whirl)
target_include_directories(whirl_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(whirl_api PUBLIC whirl::core whirl::stability whirl::transient)
target_compile_definitions(whirl_api PRIVATE WHIRL_VERSION="${PROJECT_VERSION}")
