// Reading whole text files with errors that name the file and its purpose.
#pragma once

#include <cstdint>
#include <string>

namespace baxter {

// The most a text input (scenario, SVG, poses) may hold: far above any real
// one, far below what would exhaust memory.
constexpr std::uintmax_t kMaxTextInputBytes = 64u << 20;

// Throws std::runtime_error naming the path and its purpose unless path is
// an existing regular file (not a folder, a FIFO or a device) of at most
// max_bytes, so that no input can block a run or fill the memory.
void requireRegularFile(const std::string& path, const std::string& purpose,
                        std::uintmax_t max_bytes = kMaxTextInputBytes);

// The whole content of a text file; throws std::runtime_error naming the path
// and what the file was wanted for when it cannot be read or is not a
// regular file of at most kMaxTextInputBytes (requireRegularFile).
std::string readTextFile(const std::string& path, const std::string& purpose);

// Writes text to a file through a temporary and a rename, so that a reader
// never sees half a file; throws naming the path on failure.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace baxter
