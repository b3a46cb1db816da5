# libFuzzer targets (clang only): the environment YAML loader, the OMPL.app .cfg reader, initial-path files and
# height maps. The library is instrumented too (-fsanitize=fuzzer-no-link via ompl_ext_warnings). Run them with
# scripts/fuzz.sh.
foreach(target FuzzEnvironmentYaml FuzzOmplAppConfig FuzzInitialPath FuzzHeightMap)
  add_executable(${target} ${target}.cpp)
  target_compile_definitions(${target} PRIVATE OMPL_EXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE ompl_ext::ompl_ext ompl_ext_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
