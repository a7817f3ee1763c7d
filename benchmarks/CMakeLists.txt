find_package(benchmark QUIET)
# The benchmark programs are excluded from `all` (top-level CMakeLists.txt): the target
# sotp_benchmarks builds every one of them, as `make bench` does before running them.
add_custom_target(sotp_benchmarks)
foreach(dir core sparse transcription solvers models recipes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    if(targets)
      add_dependencies(sotp_benchmarks ${targets})
    endif()
  endif()
endforeach()
