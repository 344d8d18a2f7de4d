#include "sim/mujoco_guard.h"

#include <atomic>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace glider::sim {
namespace {

// the guard active on this thread, if any: where an error jumps back to
struct Guard {
  std::jmp_buf jump;
};
thread_local Guard* active_guard = nullptr;
// what the error said; outside the guarded frame, whose locals a long jump leaves indeterminate
// if they changed after setjmp
thread_local char guard_message[1100];

std::atomic<int> caught{0};
mjfLogHandler previous_handler = nullptr;
char program_name[64] = "";

void Handler(const mjLogMessage* msg) {
  if (msg->level == mjLOG_ERROR && active_guard) {
    if (msg->func) {
      std::snprintf(guard_message, sizeof(guard_message), "%s: %s", msg->func, msg->subject);
    } else {
      std::snprintf(guard_message, sizeof(guard_message), "%s", msg->subject);
    }
    ++caught;
    std::longjmp(active_guard->jump, 1);
  }
  // a program that set MuJoCo's legacy hooks (a test fixture, say) still gets its messages
  if (msg->level == mjLOG_WARNING && mju_user_warning) {
    mju_user_warning(msg->subject);
    return;
  }
  if (msg->level == mjLOG_ERROR && mju_user_error) {
    mju_user_error(msg->subject);
    std::_Exit(1);  // an error handler must not return
  }
  if (msg->level == mjLOG_WARNING || msg->level == mjLOG_ERROR) {
    // our own error path: standard error with the program's name, no log file
    std::fprintf(stderr, "%s%sMuJoCo %s: %s\n", program_name, *program_name ? ": " : "",
                 msg->level == mjLOG_ERROR ? "error" : "warning", msg->subject);
    if (msg->level == mjLOG_ERROR) {
      // no guard: MuJoCo's contract is that an error does not return
      std::fflush(stderr);
      std::_Exit(1);
    }
    return;
  }
  if (previous_handler) previous_handler(msg);
}

// runs fn(arg) with the guard; only plain data lives in this frame, as longjmp requires
bool Run(void (*fn)(void*), void* arg, mjData* d, char* message, size_t size) {
  InstallMujocoMessages();
  Guard guard;
  guard_message[0] = '\0';
  Guard* const outer = active_guard;
  const size_t pstack = d ? d->pstack : 0;
  const size_t pbase = d ? d->pbase : 0;
  active_guard = &guard;
  if (setjmp(guard.jump) == 0) {
    fn(arg);
    active_guard = outer;
    return true;
  }
  active_guard = outer;
  if (d) {
    // the error left MuJoCo's stack frames open: close them as they were before the call
    d->pstack = pstack;
    d->pbase = pbase;
  }
  std::snprintf(message, size, "%s", guard_message);
  return false;
}

struct Call {
  void (*fn)(const mjModel*, mjData*);
  const mjModel* m;
  mjData* d;
  mjData* made;
};

bool RunCall(void (*fn)(void*), Call* call, mjData* d, std::string* error) {
  char message[1100];
  if (Run(fn, call, d, message, sizeof(message))) return true;
  if (error) *error = std::string("MuJoCo error: ") + message;
  return false;
}

}  // namespace

void InstallMujocoMessages(const char* program) {
  static std::once_flag once;
  if (program) {
    std::snprintf(program_name, sizeof(program_name), "%s", program);
  }
  std::call_once(once, [] {
    mjLogConfig config = mju_getLogConfig();
    config.logto_file = 0;
    mju_setLogConfig(config);
    previous_handler = mju_setLogHandler(&Handler);
  });
}

bool GuardedCall(void (*fn)(const mjModel*, mjData*), const mjModel* m, mjData* d,
                 std::string* error) {
  Call call{fn, m, d, nullptr};
  return RunCall([](void* c) { auto* x = static_cast<Call*>(c); x->fn(x->m, x->d); }, &call, d,
                 error);
}

mjData* GuardedMakeData(const mjModel* m, std::string* error) {
  Call call{nullptr, m, nullptr, nullptr};
  if (!RunCall([](void* c) { auto* x = static_cast<Call*>(c); x->made = mj_makeData(x->m); },
               &call, nullptr, error)) {
    return nullptr;
  }
  return call.made;
}

int CaughtMujocoErrors() { return caught.load(); }

}  // namespace glider::sim
