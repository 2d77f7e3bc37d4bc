# hosm examples: every examples/*.cpp is one executable named after the file
# (examples/01_position.cpp -> 01_position), linked to hosm_experiments (hosm::hosm and
# the paper's experiments, experiments/include) with hosm's
# warnings. New files are picked up by the next build (GLOB CONFIGURE_DEPENDS).

file(GLOB hosm_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(SORT hosm_example_sources)
foreach(hosm_example_source IN LISTS hosm_example_sources)
  cmake_path(GET hosm_example_source STEM LAST_ONLY hosm_example_name)
  if(TARGET "${hosm_example_name}")
    message(FATAL_ERROR
      "hosm: example '${hosm_example_source}' would define target "
      "'${hosm_example_name}', which already exists; rename the file")
  endif()
  add_executable("${hosm_example_name}" "${hosm_example_source}")
  target_link_libraries("${hosm_example_name}" PRIVATE hosm_experiments)
  hosm_target_warnings("${hosm_example_name}")
endforeach()

# ---------------------------------------------------------------------------
# paper_run: regenerate the paper's data and figures (not part of `all`).
#
#   cmake --workflow --preset paper          (or: cmake --build --preset paper-run)
#
# Runs, in order and only for the pieces that exist so far:
#   paper_figures  --out <build>/paper-output
#   accuracy_order --out <build>/paper-output
#   <python> examples/plot_paper.py --out <build>/paper-output
# The plotting script reads the data the two programs wrote into that
# directory and writes its figures there too; it runs with MPLBACKEND=Agg
# (no display needed). All paths are passed explicitly; the commands run in
# the build tree's examples/ directory.
# It is run by a Python 3 that can `import matplotlib` (HOSM_PAPER_PYTHON);
# without one the plotting step prints how to install matplotlib and the
# target still succeeds.
# ---------------------------------------------------------------------------
set(HOSM_PAPER_OUTPUT_DIR "${PROJECT_BINARY_DIR}/paper-output")
set(hosm_plot_script "${CMAKE_CURRENT_SOURCE_DIR}/plot_paper.py")

set(hosm_paper_commands
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${HOSM_PAPER_OUTPUT_DIR}")

foreach(hosm_paper_program IN ITEMS paper_figures accuracy_order)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${hosm_paper_program}.cpp")
    list(APPEND hosm_paper_commands
      # A bare target name is replaced by its path and makes paper_run
      # depend on building it.
      COMMAND ${hosm_paper_program} --out "${HOSM_PAPER_OUTPUT_DIR}")
  else()
    list(APPEND hosm_paper_commands
      COMMAND "${CMAKE_COMMAND}" -E echo
        "paper_run: examples/${hosm_paper_program}.cpp does not exist yet, skipping it")
  endif()
endforeach()

if(EXISTS "${hosm_plot_script}")
  # Find a Python 3 that has matplotlib: the first python3 CMake finds (e.g. a
  # pyenv/venv one on PATH) may lack it while the distribution's has it.
  set(HOSM_PAPER_PYTHON "" CACHE FILEPATH
    "Python 3 interpreter with matplotlib for examples/plot_paper.py (empty: search)")
  set(hosm_python_candidates)
  if(HOSM_PAPER_PYTHON)
    list(APPEND hosm_python_candidates "${HOSM_PAPER_PYTHON}")
  endif()
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    list(APPEND hosm_python_candidates "${Python3_EXECUTABLE}")
  endif()
  list(APPEND hosm_python_candidates /usr/bin/python3)
  list(REMOVE_DUPLICATES hosm_python_candidates)

  set(hosm_paper_python "")
  foreach(hosm_candidate IN LISTS hosm_python_candidates)
    if(NOT EXISTS "${hosm_candidate}")
      continue()
    endif()
    execute_process(
      COMMAND "${hosm_candidate}" -c "import sys, matplotlib; sys.exit(0 if sys.version_info[0] == 3 else 1)"
      RESULT_VARIABLE hosm_import_result
      OUTPUT_QUIET ERROR_QUIET
      TIMEOUT 60)
    if(hosm_import_result EQUAL 0)
      set(hosm_paper_python "${hosm_candidate}")
      break()
    endif()
  endforeach()

  if(hosm_paper_python)
    message(STATUS "hosm: paper plots use ${hosm_paper_python}")
    list(APPEND hosm_paper_commands
      COMMAND "${CMAKE_COMMAND}" -E env MPLBACKEND=Agg
        "${hosm_paper_python}" "${hosm_plot_script}" --out "${HOSM_PAPER_OUTPUT_DIR}")
  else()
    message(STATUS "hosm: no Python 3 with matplotlib found (tried: ${hosm_python_candidates}); "
      "paper_run will skip the plots")
    list(APPEND hosm_paper_commands
      COMMAND "${CMAKE_COMMAND}" -E echo
        "paper_run: no Python 3 with matplotlib found, skipping plots (install it with 'apt-get install python3-matplotlib' or 'pip install matplotlib', then re-run cmake)")
  endif()
else()
  list(APPEND hosm_paper_commands
    COMMAND "${CMAKE_COMMAND}" -E echo
      "paper_run: examples/plot_paper.py does not exist yet, skipping plots")
endif()

add_custom_target(paper_run
  ${hosm_paper_commands}
  COMMAND "${CMAKE_COMMAND}" -E echo "paper_run: output in ${HOSM_PAPER_OUTPUT_DIR}"
  USES_TERMINAL
  VERBATIM
  COMMENT "Regenerating the paper's data and figures in ${HOSM_PAPER_OUTPUT_DIR}")

# ---------------------------------------------------------------------------
# paper_docs: paper_run, then copy its figures into docs/figures/ (the images the
# README shows; commit them after looking at them). Not part of `all`.
#
#   cmake --build --preset paper --target paper_docs
# ---------------------------------------------------------------------------
set(hosm_paper_figures fig1 fig2 fig3 fig4 fig5 fig6 fig7 fig8 fig9 accuracy_order
  accuracy_order_asymptotic)
list(TRANSFORM hosm_paper_figures PREPEND "${HOSM_PAPER_OUTPUT_DIR}/")
list(TRANSFORM hosm_paper_figures APPEND ".png")
add_custom_target(paper_docs
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${PROJECT_SOURCE_DIR}/docs/figures"
  COMMAND "${CMAKE_COMMAND}" -E copy ${hosm_paper_figures} "${PROJECT_SOURCE_DIR}/docs/figures/"
  VERBATIM
  COMMENT "Copying the paper's figures into ${PROJECT_SOURCE_DIR}/docs/figures")
add_dependencies(paper_docs paper_run)

# ---------------------------------------------------------------------------
# apps_docs: run the application examples (cascade, dc_motor, two_link_arm) into
# <build>/apps-output/<name>, plot them, and copy the figures the README shows into
# docs/figures/ (commit them after looking at them). Not part of `all`; needs the
# plotting Python found above. A failed claim (exit status 1) stops the target.
#
#   cmake --build --preset paper --target apps_docs
# ---------------------------------------------------------------------------
if(hosm_paper_python)
  set(hosm_apps_commands)
  foreach(hosm_app IN ITEMS cascade dc_motor two_link_arm)
    if(TARGET ${hosm_app})
      set(hosm_app_out "${PROJECT_BINARY_DIR}/apps-output/${hosm_app}")
      list(APPEND hosm_apps_commands
        COMMAND ${hosm_app} --out "${hosm_app_out}"
        COMMAND "${CMAKE_COMMAND}" -E env MPLBACKEND=Agg "${hosm_paper_python}"
          "${CMAKE_CURRENT_SOURCE_DIR}/plot_${hosm_app}.py" --out "${hosm_app_out}"
        COMMAND "${CMAKE_COMMAND}" -E copy "${hosm_app_out}/${hosm_app}.png"
          "${PROJECT_SOURCE_DIR}/docs/figures/")
    endif()
  endforeach()
  add_custom_target(apps_docs ${hosm_apps_commands}
    USES_TERMINAL
    VERBATIM
    COMMENT "Running the application examples and copying their figures into docs/figures")
endif()

# ---------------------------------------------------------------------------
# Tests of these examples (tests/examples/): registered here, once the example
# targets and the plotting Python (hosm_paper_python) above are known.
# ---------------------------------------------------------------------------
if(HOSM_BUILD_TESTS AND EXISTS "${PROJECT_SOURCE_DIR}/tests/examples/CMakeLists.txt")
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/examples"
    "${PROJECT_BINARY_DIR}/tests/examples")
endif()

# The application examples simulate 10^5 ... 10^6 plant sub-steps per law: built with -O2 even
# in Debug, so that their ctests (tests/examples) stay affordable in the test preset.
foreach(hosm_app_example IN ITEMS cascade dc_motor two_link_arm)
  if(TARGET ${hosm_app_example})
    target_compile_options(${hosm_app_example} PRIVATE $<$<CONFIG:Debug>:-O2>)
  endif()
endforeach()
