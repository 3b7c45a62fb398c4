#include "stop_signals.h"

#include <climits>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace hvp::app {
namespace {

volatile std::sig_atomic_t caught = 0;
volatile std::sig_atomic_t running = 0;  // catch_stop_signals() was called
char owned_dir[PATH_MAX] = "";           // remove_when_killed()'s folder

// Only async-signal-safe calls: rmdir, signal, raise.
void die_of(int sig) {
    if (owned_dir[0]) rmdir(owned_dir);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

extern "C" void on_signal(int sig) {
    if (!running || caught) return die_of(sig);  // before the run, or the second one
    caught = sig;
}

}  // namespace

void catch_stop_signals() {
    running = 1;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}

int stop_signal() { return caught; }

void remove_when_killed(const std::string& dir) {
    if (dir.size() >= sizeof owned_dir) return;  // a folder name no mkdtemp() makes
    std::memcpy(owned_dir, dir.c_str(), dir.size() + 1);
    if (running) return;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}

}  // namespace hvp::app
