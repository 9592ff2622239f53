#pragma once

namespace gcstream::run {

// SIGTERM and SIGINT (a batch system's time limit, Ctrl-C) only set a flag; the run
// loop checks it between steps, writes a checkpoint and stops cleanly.
void install_stop_handlers();
bool stop_requested();

}  // namespace gcstream::run
