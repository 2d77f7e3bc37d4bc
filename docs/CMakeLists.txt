# hosm's API reference: Doxygen over include/hosm (HOSM_BUILD_DOCS=ON, target `docs`).
#
#   cmake --workflow --preset docs     -> build/docs/docs/api/html/index.html
#
# Doxyfile.in is configured into the build directory. WARN_AS_ERROR=YES there: an undocumented
# public entity (or a doc comment Doxygen cannot parse) fails the build.

find_package(Doxygen 1.9)
if(NOT DOXYGEN_FOUND)
  message(FATAL_ERROR
    "hosm: HOSM_BUILD_DOCS=ON needs Doxygen >= 1.9. Install it with "
    "cmake/install-dependencies.sh --all (Debian/Ubuntu package 'doxygen').")
endif()

set(HOSM_DOCS_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/api")
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

file(GLOB_RECURSE hosm_doc_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/hosm/*.hpp")
add_custom_command(
  OUTPUT "${HOSM_DOCS_OUTPUT_DIR}/html/index.html"
  # Start from an empty output directory, so that pages of removed entities do not linger.
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${HOSM_DOCS_OUTPUT_DIR}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${HOSM_DOCS_OUTPUT_DIR}"
  COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" "${PROJECT_SOURCE_DIR}/docs/equations.md"
          ${hosm_doc_headers}
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "Doxygen: API reference of include/hosm (warnings are errors)"
  VERBATIM)
add_custom_target(docs ALL DEPENDS "${HOSM_DOCS_OUTPUT_DIR}/html/index.html")
message(STATUS "hosm: API reference (target docs) -> ${HOSM_DOCS_OUTPUT_DIR}/html/index.html")
