# Common compile flags for every sotp target.
#
# The warnings are those the anchor projects (Ceres, Drake, Pinocchio) build with and that cost
# little; third-party headers come in as SYSTEM includes (imported targets), so they stay quiet.
# SOTP_WERROR turns them into errors; CI (.ci/run) sets it, users' compilers need not.
option(SOTP_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
set(SOTP_WARNING_FLAGS -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Woverloaded-virtual -Wpedantic)
function(sotp_target_defaults target)
  target_compile_options(${target} PRIVATE ${SOTP_WARNING_FLAGS})
  if(SOTP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
