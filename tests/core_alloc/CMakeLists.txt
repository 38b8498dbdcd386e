# SPDX-License-Identifier: GPL-3.0-or-later
# Its own executable: it replaces the global operator new and delete, which would count every
# allocation of every other suite in test_core too.
add_executable(test_core_alloc test_sim_allocations.cpp)
target_link_libraries(test_core_alloc PRIVATE dualcrane_core GTest::gtest GTest::gtest_main)
dualcrane_warnings(test_core_alloc)
gtest_discover_tests(test_core_alloc DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)
