// The translation unit that owns the tests' precompiled header (target hosm_test_pch,
// HOSM_TEST_PCH in tests/CMakeLists.txt): CMake compiles the header list given there into
// a precompiled header, and every test target reuses it. Nothing else is compiled here.
