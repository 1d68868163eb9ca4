// Tests that need IPOPT (the reference QP backend, the NLP planner, scenarios with
// `planner: nlp` or `mpc.backend: ipopt`) skip themselves in a build configured with
// -DALPHRED_WITH_IPOPT=OFF, saying why; everything else runs unchanged.
#pragma once

#include <gtest/gtest.h>

#include "qp/ipopt_solver.h"

#define ALPHRED_SKIP_WITHOUT_IPOPT()                                                  \
  do {                                                                                \
    if (!::alphred::qp::IpoptAvailable())                                             \
      GTEST_SKIP() << "needs IPOPT (this build: -DALPHRED_WITH_IPOPT=OFF)";           \
  } while (false)
