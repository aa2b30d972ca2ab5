#pragma once
/// @file error.hpp
/// The one exception hierarchy of libzome. Library code never prints and exits: it throws one of
/// these with a message that says what went wrong, where, and (when possible) how to fix it.
/// The CLI maps them to one-line errors and exit codes; plugins catch them at the slot.
#include <stdexcept>
#include <string>

namespace zome {

/// Base of every libzome error.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Bad input data (a mesh or model file, a malformed field). The message names the file/element.
class InputError : public Error {
public:
  using Error::Error;
};

/// An option outside its allowed range. The message names the field, the value and the range.
class OptionsError : public Error {
public:
  using Error::Error;
};

/// Exact arithmetic would overflow, or a numeric routine failed.
class NumericError : public Error {
public:
  using Error::Error;
};

/// The user (or a time limit) asked the engine to stop; thrown at a consistent state.
class Cancelled : public Error {
public:
  using Error::Error;
};

}  // namespace zome

/// Invariant check that stays on in release builds (these guard exactness, not speed).
#define ZOME_ASSERT(cond, msg)                                                                    \
  do {                                                                                            \
    if (!(cond))                                                                                  \
      throw ::zome::Error(std::string("internal error: ") + (msg) + " (" + __FILE__ + ":" +     \
                          std::to_string(__LINE__) + ")");                                        \
  } while (0)
