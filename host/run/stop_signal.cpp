#include "run/stop_signal.h"

#include <csignal>

namespace gcstream::run {
namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop(int) { g_stop = 1; }
}  // namespace

void install_stop_handlers() {
  std::signal(SIGTERM, on_stop);
  std::signal(SIGINT, on_stop);
}
bool stop_requested() { return g_stop != 0; }

}  // namespace gcstream::run
