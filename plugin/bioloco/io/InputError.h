#pragma once
/** @file
 * The one exception type for bad user input (model, controller and scenario files, command lines).
 * Its message always names where the problem is: "FILE:LINE:COLUMN: key 'KEY': what is wrong".
 */
#include <stdexcept>
#include <string>

namespace bioloco {

/** Bad input. Tools catch it, print what(), and exit with status 2. */
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace bioloco
