#pragma once
/// @file atomic_file.hpp
/// Every writer of libzome goes through here: the content is written to a temporary file beside
/// the target and renamed over it, so a reader never sees a half-written file (and a failure
/// leaves the old file, if any, untouched).
#include <string>

namespace zome::io {

/// Writes `content` to `path` atomically. Throws zome::Error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Reads a whole file. Throws zome::InputError naming the path if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace zome::io
