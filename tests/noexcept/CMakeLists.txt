# tests/noexcept: the hot-path headers compiled without exceptions, run as a ctest.
#
# noexcept_eq14 includes every hosm header, builds the paper's eq. 14 loop through the
# non-throwing factories (paper::try_eq14, try_make) and runs it; it also shows that bad
# arguments come back as error values. Added by tests/CMakeLists.txt (add_subdirectory).
add_executable(noexcept_eq14 noexcept_eq14.cpp)
target_link_libraries(noexcept_eq14 PRIVATE hosm::hosm)
hosm_target_warnings(noexcept_eq14)
if(MSVC OR CMAKE_CXX_COMPILER_FRONTEND_VARIANT STREQUAL "MSVC")
  target_compile_options(noexcept_eq14 PRIVATE /EHs-c-)
  target_compile_definitions(noexcept_eq14 PRIVATE _HAS_EXCEPTIONS=0)
else()
  target_compile_options(noexcept_eq14 PRIVATE -fno-exceptions)
endif()

add_test(NAME noexcept_eq14 COMMAND noexcept_eq14)
set_tests_properties(noexcept_eq14 PROPERTIES LABELS noexcept)

# noexcept_result_value: value() of an error Result aborts (through
# HOSM_CONFIG_FAILURE_HANDLER) instead of being undefined; exit 0 only on that path.
add_executable(noexcept_result_value noexcept_result_value.cpp)
target_link_libraries(noexcept_result_value PRIVATE hosm::hosm)
hosm_target_warnings(noexcept_result_value)
if(MSVC OR CMAKE_CXX_COMPILER_FRONTEND_VARIANT STREQUAL "MSVC")
  target_compile_options(noexcept_result_value PRIVATE /EHs-c-)
  target_compile_definitions(noexcept_result_value PRIVATE _HAS_EXCEPTIONS=0)
else()
  target_compile_options(noexcept_result_value PRIVATE -fno-exceptions)
endif()
add_test(NAME noexcept_result_value COMMAND noexcept_result_value)
set_tests_properties(noexcept_result_value PROPERTIES LABELS noexcept
  PASS_REGULAR_EXPRESSION "aborted, as it must")
