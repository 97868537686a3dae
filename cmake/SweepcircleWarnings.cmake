# SPDX-License-Identifier: MIT
# Warning flags for the project's own targets (never forced on a host project).
add_library(sweepcircle_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sweepcircle_warnings INTERFACE -Wall -Wextra -Wpedantic)
  if(SWEEPCIRCLE_WERROR)
    target_compile_options(sweepcircle_warnings INTERFACE -Werror)
  endif()
endif()
