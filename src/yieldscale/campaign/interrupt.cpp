#include "yieldscale/campaign/interrupt.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include <pthread.h>

namespace ys::campaign {

InterruptExit::InterruptExit(std::function<std::string(const char*)> message, std::mutex* lock)
    : message_(std::move(message)), lock_(lock) {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set_, &old_);
  watcher_ = std::thread([this] {
    while (!stop_) {
      const timespec wait{0, 100'000'000};  // 0.1 s: how long the destructor may wait
      const int sig = sigtimedwait(&set_, nullptr, &wait);
      if (sig > 0) exit_on(sig);
    }
  });
}

InterruptExit::~InterruptExit() {
  stop_ = true;
  watcher_.join();
  const timespec none{0, 0};
  if (const int sig = sigtimedwait(&set_, nullptr, &none); sig > 0) exit_on(sig);
  pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

void InterruptExit::exit_on(int sig) {
  const char* name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "signal";
  std::mutex* lock = lock_.load();
  if (lock) lock->lock();  // held until the process ends: no store write starts or is half done
  const std::string text = message_ ? message_(name) : std::string();
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
  std::_Exit(128 + sig);
}

}  // namespace ys::campaign
