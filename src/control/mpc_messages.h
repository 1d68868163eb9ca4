// The MPC as its own loop (D 2.3 runs it at 150 Hz beside the 700 Hz PD): the locomotion
// controller posts a request (the MPC input it built from this cycle's state) at the MPC
// rate; the MPC unit (control/mpc_unit.h) solves the latest request and publishes the
// solution; the controller plays the latest solution's forces stage by stage. Both
// messages are fixed size (mailbox topics).
#pragma once

#include <cstdint>

#include "core/mailbox.h"
#include "core/timing_buffer.h"
#include "mpc/mpc_problem.h"
#include "mpc/mpc_solver.h"

namespace alphred {

struct MpcRequest {
  double t_s = 0.0;            // the state's time (stage 0 of the horizon)
  bool reset_safety = false;   // clear the solver's failure latch first (controller Reset())
  mpc::MpcInput input;
};

struct MpcSolution {
  double t_request_s = 0.0;    // stage 0's time: the request's t_s
  std::uint64_t request_sequence = 0;
  mpc::MpcResult result;
};

// Called by the controller right after it posted a request. In lockstep the MPC unit solves
// then (zero simulated compute time: today's schedule, bit for bit); on a thread or a
// process the unit picks the request up itself and the trigger is not set.
class MpcTrigger {
 public:
  virtual ~MpcTrigger() = default;
  virtual void RequestPosted() = 0;
  // Each control cycle: an MPC that answers later (runtime/process_mpc.h free-running)
  // delivers its latest solution here; nothing otherwise.
  virtual void Poll() {}
};

// The controller's end of the MPC link.
struct MpcPort {
  Mailbox<MpcRequest>* request = nullptr;
  const Mailbox<MpcSolution>* solution = nullptr;
  MpcTrigger* trigger = nullptr;              // lockstep only
  const TimingBuffer* timings = nullptr;      // the unit's solve times (formulate + solve)
};

}  // namespace alphred
