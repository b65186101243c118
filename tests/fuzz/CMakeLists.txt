# The case-reader fuzz target (libFuzzer, clang only): the reader's sources (io, units, and
# the speed profile it checks the sample rate with) built with coverage and ASan/UBSan,
# nothing else of whirl. Run: see README, "Reliability".
file(GLOB WHIRL_READER_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/io/*.cc ${PROJECT_SOURCE_DIR}/src/units/*.cc)
list(APPEND WHIRL_READER_SOURCES ${PROJECT_SOURCE_DIR}/src/model/speed_profile.cc)
add_executable(case_reader_fuzz case_reader_fuzz.cc ${WHIRL_READER_SOURCES})
target_include_directories(case_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(case_reader_fuzz PRIVATE Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus)
set(WHIRL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
target_compile_options(case_reader_fuzz PRIVATE -g ${WHIRL_FUZZ_FLAGS})
target_link_options(case_reader_fuzz PRIVATE ${WHIRL_FUZZ_FLAGS})
