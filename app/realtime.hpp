#pragma once
// `--rt-priority N`: the calling thread (the control loop) runs SCHED_FIFO at priority N and
// the process's memory is locked (mlockall), so that neither time-shared processes nor page
// faults delay a tick. Called after every other thread has started (telemetry, DDS): threads
// inherit the policy of the thread that creates them. Not hard real time: the kernel here is
// not PREEMPT_RT; TickTiming measures what it gives.
#include <string>

namespace stance::app {

inline constexpr int kMinRtPriority = 1;
// The loop's watchdog thread runs one above the loop; 99 is left to the kernel's own.
inline constexpr int kMaxRtPriority = 97;

// Locks the process's memory and makes the calling thread SCHED_FIFO at `priority` (1-98).
// Throws std::runtime_error naming the call that failed, errno's text and what it needs;
// nothing is left half-applied.
void enter_realtime(int priority);
// The calling thread only: SCHED_FIFO at `priority` (after enter_realtime).
void set_thread_fifo_priority(int priority);

}  // namespace stance::app
