#pragma once
// How many times the global operator new has run in this test binary. The control tick's
// code must not allocate after construction (it runs on the control thread every tick):
// allocation_counter.cpp replaces operator new to count, once for every allocation test.
namespace stance::control::testing {

long allocations();

}  // namespace stance::control::testing
