// Counting heap allocations: the test binary replaces the global operator new
// (allocation_counter.cpp) with one that counts, on the calling thread only, while an
// AllocationCounter is alive, so a test can show that a loop allocates nothing
// (core/env/RULES.md section 7; the Python module's batch, plugins/python/README.md).
#pragma once

namespace uavmarl::test {

class AllocationCounter {
 public:
  AllocationCounter();  // starts counting at zero on this thread
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  // operator new calls on this thread since construction.
  long count() const;
};

}  // namespace uavmarl::test
