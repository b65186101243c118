# Google Benchmark executables; bench/figures.sh runs them and prints the README table.
find_package(benchmark REQUIRED)
file(GLOB benches CONFIGURE_DEPENDS *_bench.cc)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE whirl::core whirl::stability whirl::transient
    benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
