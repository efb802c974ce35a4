#include "granclock/interrupt.hpp"

#include <csignal>

namespace granclock {

namespace {

volatile std::sig_atomic_t interrupt_flag = 0;

extern "C" void on_interrupt(int) {
    interrupt_flag = 1;
}

struct sigaction previous_int, previous_term;

} // namespace

InterruptGuard::InterruptGuard() {
    interrupt_flag = 0;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    // The first signal asks for a clean stop; the handler then gives way to the default.
    action.sa_flags = SA_RESTART | SA_RESETHAND;
    sigaction(SIGINT, &action, &previous_int);
    sigaction(SIGTERM, &action, &previous_term);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &previous_int, nullptr);
    sigaction(SIGTERM, &previous_term, nullptr);
}

bool interrupted() {
    return interrupt_flag != 0;
}

} // namespace granclock
