// Python threads may call one object's methods at the same time, and the methods that
// release the GIL (stepping, acting) would then race on the object's buffers. Each such
// call, and each call that changes the object, holds the object's InUse flag; the flag is
// taken while the GIL is held, so two threads cannot both take it, and the second caller
// gets a clear RuntimeError instead of undefined behaviour. One object is for one thread at
// a time (plugins/python/README.md); use one VecEnv or Policy per thread.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>

namespace uavmarl::python {

struct InUse {
  std::atomic<bool> flag{false};
};

class HoldInUse {
 public:
  HoldInUse(InUse& in_use, const char* what) : in_use_(in_use) {
    if (in_use_.flag.exchange(true)) {
      throw std::runtime_error(std::string(what) +  // Python: RuntimeError
                               " is in use by another Python thread; use one object per thread");
    }
  }
  ~HoldInUse() { in_use_.flag.store(false); }
  HoldInUse(const HoldInUse&) = delete;
  HoldInUse& operator=(const HoldInUse&) = delete;

 private:
  InUse& in_use_;
};

}  // namespace uavmarl::python
