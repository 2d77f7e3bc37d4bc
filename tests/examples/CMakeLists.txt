# Tests of the paper examples (examples/paper_figures.cpp, examples/accuracy_order.cpp,
# examples/plot_paper.py), added from examples/CMakeLists.txt once the example targets and
# the plotting Python (hosm_paper_python) are known.
#
#   examples_cli      bad options exit with status 2, print one line naming the option and
#                     write nothing; --help; short runs write the CSV files with the exact
#                     headers and one row per sample/scenario (run_cli_test.cmake).
#   examples_figures  a short run of both programs, then plot_paper.py, then
#                     check_figures.py: fig1..fig9.png and accuracy_order.png exist, are PNG
#                     images of the expected size and are not blank (run_figures_test.cmake).
#                     Registered only when a Python 3 with matplotlib was found (.ci/run
#                     installs python3-matplotlib).

foreach(hosm_example_program IN ITEMS paper_figures accuracy_order)
  if(NOT TARGET ${hosm_example_program})
    message(STATUS "hosm: example ${hosm_example_program} missing, example tests not added")
    return()
  endif()
endforeach()

add_test(NAME examples_cli
  COMMAND "${CMAKE_COMMAND}"
    "-DPAPER_FIGURES=$<TARGET_FILE:paper_figures>"
    "-DACCURACY_ORDER=$<TARGET_FILE:accuracy_order>"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.cmake")
set_tests_properties(examples_cli PROPERTIES LABELS "examples" TIMEOUT 600)

# examples_cli_contract (issue 13): strict numbers, validation before computation, statuses
# 2/3/4, --out left as it was by a failed or killed run (run_cli_contract_test.cmake).
if(TARGET law_comparison)
  add_test(NAME examples_cli_contract
    COMMAND "${CMAKE_COMMAND}"
      "-DPAPER_FIGURES=$<TARGET_FILE:paper_figures>"
      "-DACCURACY_ORDER=$<TARGET_FILE:accuracy_order>"
      "-DLAW_COMPARISON=$<TARGET_FILE:law_comparison>"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-contract"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_cli_contract_test.cmake")
  set_tests_properties(examples_cli_contract PROPERTIES LABELS "examples" TIMEOUT 600)
  # examples_law_comparison_double_integrator (issue 17 item 8): part 2's table, one row per
  # law, finite, each law's max|y| over [tf/2, tf] below its bound (run_law_comparison_test.cmake).
  add_test(NAME examples_law_comparison_double_integrator
    COMMAND "${CMAKE_COMMAND}"
      "-DLAW_COMPARISON=$<TARGET_FILE:law_comparison>"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/law-comparison-double-integrator"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_law_comparison_test.cmake")
  set_tests_properties(examples_law_comparison_double_integrator PROPERTIES LABELS "examples"
    TIMEOUT 300)
endif()

if(hosm_paper_python)
  add_test(NAME examples_figures
    COMMAND "${CMAKE_COMMAND}"
      "-DPAPER_FIGURES=$<TARGET_FILE:paper_figures>"
      "-DACCURACY_ORDER=$<TARGET_FILE:accuracy_order>"
      "-DPYTHON=${hosm_paper_python}"
      "-DPLOT_SCRIPT=${PROJECT_SOURCE_DIR}/examples/plot_paper.py"
      "-DCHECK_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/figures"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_figures_test.cmake")
  set_tests_properties(examples_figures PROPERTIES LABELS "examples" TIMEOUT 600)
else()
  message(STATUS "hosm: no Python 3 with matplotlib, test examples_figures not added "
    "(install python3-matplotlib and re-run cmake)")
endif()

# The README's first example runs and reaches the paper's accuracy (it exits 1 otherwise).
if(TARGET quickstart)
  add_test(NAME examples_quickstart COMMAND quickstart)
  set_tests_properties(examples_quickstart PROPERTIES LABELS "examples" TIMEOUT 300)
endif()

# design_gains (hosm::design): its command-line contract (bad input: status 2, one line), and
# a run on a random plant that must land within the predicted band with the monitors converged.
if(TARGET design_gains)
  add_test(NAME examples_design_gains_cli
    COMMAND "${CMAKE_COMMAND}" "-DDESIGN_GAINS=$<TARGET_FILE:design_gains>"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_design_gains_test.cmake")
  set_tests_properties(examples_design_gains_cli PROPERTIES LABELS "examples" TIMEOUT 600)
  add_test(NAME examples_design_gains
    COMMAND design_gains --L1 1 --L2 1 --T 1e-3 --seed 1)
  set_tests_properties(examples_design_gains PROPERTIES LABELS "examples" TIMEOUT 300)
endif()

# The application examples (issue 15): each one's command-line contract, its claims (the
# program exits 1 when a claim it prints fails), metrics.csv and, with matplotlib, its
# figures (run_app_example_test.cmake).
function(hosm_add_app_example_test program header rows figures size)
  if(NOT TARGET ${program})
    return()
  endif()
  set(plot_args)
  if(hosm_paper_python)
    list(APPEND plot_args "-DPYTHON=${hosm_paper_python}"
      "-DPLOT_SCRIPT=${PROJECT_SOURCE_DIR}/examples/plot_${program}.py"
      "-DCHECK_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py"
      "-DFIGURES=${figures}" "-DFIGURE_SIZE=${size}")
  endif()
  add_test(NAME examples_${program}
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:${program}>"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${program}"
      "-DMETRICS_HEADER=${header}" "-DMETRICS_ROWS=${rows}" "-DRUN_ARGS=${ARGN}"
      ${plot_args}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_app_example_test.cmake")
  set_tests_properties(examples_${program} PROPERTIES LABELS "examples" TIMEOUT 600)
endfunction()

hosm_add_app_example_test(cascade
  "outer_law,max_abs_speed_error,rms_speed_error,max_abs_current_error,rms_current_error,command_rate_rms,command_rate_hf,actuator_rate_max,actuator_rate_rms,actuator_rate_hf,control_energy"
  4 "cascade.png" "864x648")
hosm_add_app_example_test(dc_motor
  "law,max_abs_error,rms_error,current_ripple_rms,max_abs_current,chattering_hf,mean_abs_dudot_change"
  5 "dc_motor.png" "768x576")
hosm_add_app_example_test(two_link_arm
  "law,max_abs_error_1,max_abs_error_2,rms_error_1,rms_error_2,torque_hf_1,torque_hf_2,torque_dudot_1,torque_dudot_2,prefault_max_error_1,prefault_max_error_2,fault_max_error_1,fault_max_error_2,recovery_time_1,faults_1,faults_2"
  3 "two_link_arm.png" "768x576")
