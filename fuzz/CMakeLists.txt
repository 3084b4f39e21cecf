# One libFuzzer binary per loader, from one entry point (fuzz_loader.cpp); `make fuzz` runs them.
foreach(input scenario model urdf)
  string(TOUPPER ${input} upper)
  string(SUBSTRING ${upper} 0 1 first)
  string(SUBSTRING ${input} 1 -1 rest)
  add_executable(fuzz_${input} fuzz_loader.cpp loader_probe.cpp)
  target_link_libraries(fuzz_${input} PRIVATE hydroleg_core)
  target_link_options(fuzz_${input} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${input} PRIVATE
    HYDROLEG_FUZZ_INPUT=${first}${rest} HYDROLEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
