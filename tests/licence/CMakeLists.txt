# SPDX-License-Identifier: MIT
# The licence of every source file (check_spdx.cmake), and the checker on a tree made to fail.
add_test(NAME licence_spdx_identifiers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.cmake)
set_tests_properties(licence_spdx_identifiers PROPERTIES LABELS unit)

# Not a git checkout, so it is walked: the files lacking the line are listed, the data and the
# build tree (a CMakeCache.txt) are skipped, a #! line comes first.
set(_fixture ${CMAKE_CURRENT_BINARY_DIR}/spdx_fixture)
file(REMOVE_RECURSE ${_fixture})
file(WRITE ${_fixture}/good.cpp "// SPDX-License-Identifier: MIT\nint good;\n")
file(WRITE ${_fixture}/scripts/tool "#!/bin/sh\n# SPDX-License-Identifier: MIT\n")
file(WRITE ${_fixture}/missing.cpp "int missing;\n")
file(WRITE ${_fixture}/late.sh "#!/bin/sh\n\n# SPDX-License-Identifier: MIT\n")
file(WRITE ${_fixture}/notes.txt "not a source file\n")
file(WRITE ${_fixture}/fuzz/corpus/t/seed.c "data\n")
file(WRITE ${_fixture}/build/CMakeCache.txt "")
file(WRITE ${_fixture}/build/generated.cpp "int generated;\n")
add_test(NAME licence_spdx_checker_lists_missing
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${_fixture} -DMIN_FILES=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.cmake)
set_tests_properties(licence_spdx_checker_lists_missing PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "\n *late\\.sh\n *missing\\.cpp\n"
  FAIL_REGULAR_EXPRESSION "good\\.cpp|scripts/tool|notes\\.txt|seed\\.c|generated\\.cpp|all say MIT")
