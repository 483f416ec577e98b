#pragma once

// Counts every global operator new of a test executable that links
// `intentscope_allocation_counter` (allocation_counter.cpp replaces the
// allocation functions; they only count). For the "no allocation per frame"
// tests: take the count before and after the code under test.

namespace intentscope::testing {

long AllocationCount();

}  // namespace intentscope::testing
