#pragma once
// CaseResult <-> bytes, for sending results between MPI ranks. Doubles travel as their bits,
// so a result is the same on rank 0 as where it was computed.

#include <string>

#include "study/case_runner.h"

namespace atb::study {

std::string encodeCaseResult(const CaseResult& result);
// Throws std::runtime_error if the bytes are not an encoded result.
CaseResult decodeCaseResult(const std::string& bytes);

}  // namespace atb::study
