#include "core/exec/interrupt.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <csignal>
#include <functional>
#include <thread>

namespace uavmarl {

struct InterruptWatch::Impl {
  boost::asio::io_context io;
  boost::asio::signal_set signals{io, SIGINT, SIGTERM};
  std::thread thread;
};

InterruptWatch::InterruptWatch() : impl_(std::make_unique<Impl>()) {
  // A second signal while the first is being handled still only sets the flag: the work
  // finishes its checkpoint rather than leaving a torn file.
  auto arm = std::make_shared<std::function<void()>>();
  *arm = [this, arm_weak = std::weak_ptr<std::function<void()>>(arm)] {
    impl_->signals.async_wait([this, arm_weak](const boost::system::error_code& error, int number) {
      if (error) return;
      signal_.store(number);
      flag_.store(true);
      if (auto again = arm_weak.lock()) (*again)();
    });
  };
  (*arm)();
  impl_->thread = std::thread([this, arm] { impl_->io.run(); });
}

InterruptWatch::~InterruptWatch() {
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

}  // namespace uavmarl
