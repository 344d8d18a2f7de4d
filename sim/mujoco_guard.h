// MuJoCo's errors (mju_error: an arena out of memory, a bad model in a step) end the process by
// default. The front ends call MuJoCo through these guards instead: an error inside comes back
// as false and a message, the process and the data live on. MuJoCo's warnings go to standard
// error with our program's name, never to a MUJOCO_LOG.TXT in the working directory.
#ifndef GLIDER_SIM_MUJOCO_GUARD_H_
#define GLIDER_SIM_MUJOCO_GUARD_H_

#include <string>

#include <mujoco/mujoco.h>

namespace glider::sim {

// installs our log handler once per process (each guard below does it too); `program` prefixes
// the warnings printed on standard error
void InstallMujocoMessages(const char* program = nullptr);

// runs fn(m, d) (mj_step, mj_forward, or a lambda without captures) behind the guard; false with
// MuJoCo's message on an error. After an error the data's stack is closed again, so the data
// can be reset or stepped on.
bool GuardedCall(void (*fn)(const mjModel*, mjData*), const mjModel* m, mjData* d,
                 std::string* error);
inline bool GuardedStep(const mjModel* m, mjData* d, std::string* error) {
  return GuardedCall(mj_step, m, d, error);
}
inline bool GuardedForward(const mjModel* m, mjData* d, std::string* error) {
  return GuardedCall(mj_forward, m, d, error);
}
// mj_makeData behind the guard; null with the message on an error
mjData* GuardedMakeData(const mjModel* m, std::string* error);

// the number of MuJoCo errors caught so far in this process (for tests)
int CaughtMujocoErrors();

}  // namespace glider::sim

#endif  // GLIDER_SIM_MUJOCO_GUARD_H_
