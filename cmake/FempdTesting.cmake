# Test helpers: every MPI test is registered once per rank count.
#
#   fempd_add_gtest(NAME name SOURCES a.cpp b.cpp RANKS 1 2 3 [LABELS quick])
#   fempd_add_cli_test(NAME name RANKS 1 2 ARGS run scene.yaml ... [EXPECT_FAIL regex])
#   fempd_add_shell_test(NAME name RANKS 1 2 SCRIPT "sh commands" [EXPECT_FAIL regex])
# EXPECT_FAIL means exit code 2 (every fempd error, on every rank) and the regex.

execute_process(COMMAND id -u OUTPUT_VARIABLE FEMPD_UID OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FEMPD_MPI_FLAGS --oversubscribe)
if(FEMPD_UID STREQUAL "0")
  list(APPEND FEMPD_MPI_FLAGS --allow-run-as-root)
endif()
set(FEMPD_TEST_ENV "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

function(fempd_mpi_command out np)
  set(${out} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${FEMPD_MPI_FLAGS} PARENT_SCOPE)
endfunction()

function(fempd_add_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;RANKS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/test_main.cpp)
  target_link_libraries(${T_NAME} PRIVATE fempd_test_support)
  foreach(np ${T_RANKS})
    fempd_mpi_command(mpi ${np})
    add_test(NAME ${T_NAME}.np${np} COMMAND ${mpi} $<TARGET_FILE:${T_NAME}>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${T_NAME}.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300
                         ENVIRONMENT "${FEMPD_TEST_ENV}" LABELS "${T_LABELS}")
  endforeach()
endfunction()

# One test through cmake/run_expecting.cmake: RUN_ARG is -DCOMMAND=... or
# -DSHELL_SCRIPT=...; EXPECT_FAIL (exit code 2 and its regex) or EXPECT_OUTPUT.
function(fempd_register_expecting name np run_arg expect_fail expect_output labels)
  set(expect_code 0)
  set(regex "${expect_output}")
  if(NOT "${expect_fail}" STREQUAL "")
    set(expect_code 2)
    set(regex "${expect_fail}")
  endif()
  add_test(NAME ${name}.np${np}
           COMMAND ${CMAKE_COMMAND} "${run_arg}" "-DEXPECT_CODE=${expect_code}"
                   "-DEXPECT_REGEX=${regex}" -P ${PROJECT_SOURCE_DIR}/cmake/run_expecting.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name}.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300
                       ENVIRONMENT "${FEMPD_TEST_ENV}" LABELS "${labels}")
endfunction()

# Runs the fempd executable; with EXPECT_FAIL it must exit non-zero and print
# output matching the regex (both are checked, cf. cmake/run_expecting.cmake).
function(fempd_add_cli_test)
  cmake_parse_arguments(T "" "NAME;EXPECT_FAIL;EXPECT_OUTPUT" "RANKS;ARGS;LABELS;FIXTURES_SETUP" ${ARGN})
  foreach(np ${T_RANKS})
    fempd_mpi_command(mpi ${np})
    set(cmd ${mpi} $<TARGET_FILE:fempd> ${T_ARGS})
    string(REPLACE ";" "|" cmd_escaped "${cmd}")  # run_expecting.cmake splits on |
    string(REPLACE "@NP@" "${np}" cmd_escaped "${cmd_escaped}")
    fempd_register_expecting(${T_NAME} ${np} "-DCOMMAND=${cmd_escaped}" "${T_EXPECT_FAIL}" "${T_EXPECT_OUTPUT}"
                             "${T_LABELS}")
    if(T_FIXTURES_SETUP)
      set_tests_properties(${T_NAME}.np${np} PROPERTIES FIXTURES_SETUP "${T_FIXTURES_SETUP}")
    endif()
  endforeach()
endfunction()

# A shell script, for what needs pipes or several runs: @MPIRUN@ (mpirun -np N with
# fempd's flags), @FEMPD@ (the executable), @NP@ and @BUILD@ are substituted.
function(fempd_add_shell_test)
  cmake_parse_arguments(T "" "NAME;SCRIPT;EXPECT_FAIL;EXPECT_OUTPUT" "RANKS;LABELS" ${ARGN})
  foreach(np ${T_RANKS})
    fempd_mpi_command(mpi ${np})
    string(REPLACE ";" " " mpi_text "${mpi}")
    set(script "${T_SCRIPT}")
    string(REPLACE "@MPIRUN@" "${mpi_text}" script "${script}")
    string(REPLACE "@FEMPD@" "$<TARGET_FILE:fempd>" script "${script}")
    string(REPLACE "@NP@" "${np}" script "${script}")
    string(REPLACE "@BUILD@" "${CMAKE_BINARY_DIR}" script "${script}")
    fempd_register_expecting(${T_NAME} ${np} "-DSHELL_SCRIPT=${script}" "${T_EXPECT_FAIL}" "${T_EXPECT_OUTPUT}"
                             "${T_LABELS}")
  endforeach()
endfunction()
