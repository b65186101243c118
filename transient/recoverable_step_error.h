// RecoverableStepError: a trial state of the run-up that IDA should retreat from with a
// smaller step (non-finite values, a massless force balance without a solution near the
// predictor). The SUNDIALS callbacks map it to a recoverable flag (ida_session.cc).
#pragma once

#include <stdexcept>

namespace whirl {

class RecoverableStepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace whirl
