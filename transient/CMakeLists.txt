# whirl::transient: SUNDIALS run-ups, speed profiles, recorders, spectrograms, onsets, and
# the analyses that join them with stability/ (transient steady states, verify).
# The run-up: runup.cc (driver) on ida_session (SUNDIALS) and runup_problem, which composes
# reduced_dae, runup_tolerances, massless_balance and runup_jacobian (private headers).
file(GLOB WHIRL_TRANSIENT_SOURCES CONFIGURE_DEPENDS *.cc)
add_library(whirl_transient ${WHIRL_TRANSIENT_SOURCES})
add_library(whirl::transient ALIAS whirl_transient)
target_include_directories(whirl_transient PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(whirl_transient PUBLIC whirl::core whirl::stability
  PRIVATE SUNDIALS::ida SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolklu
          PkgConfig::FFTW3)
