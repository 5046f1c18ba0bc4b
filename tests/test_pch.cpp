// The source of animat_test_pch (tests/CMakeLists.txt): the target exists to build the tests'
// precompiled header once; this file adds nothing to it.
