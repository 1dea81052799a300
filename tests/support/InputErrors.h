#pragma once
// The message of an InputError a piece of test code throws, for tests of file:line:column:key messages.
#include <gtest/gtest.h>

#include <string>

#include "bioloco/io/InputError.h"

namespace bioloco::test {

/** The message of the InputError that `f` throws, or "" when it throws none (a load that is accepted). */
template <class F>
std::string inputErrorOrEmpty(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/** The message of the InputError that `f` throws; "" and a test failure if it throws none. */
template <class F>
std::string inputErrorOf(F f) {
  const std::string m = inputErrorOrEmpty(f);
  if (m.empty()) ADD_FAILURE() << "no InputError";
  return m;
}

}  // namespace bioloco::test
