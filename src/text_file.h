// Reading whole text files with errors that name the file and its purpose.
#pragma once

#include <string>

namespace baxter {

// The whole content of a text file; throws std::runtime_error naming the path
// and what the file was wanted for when it cannot be read.
std::string readTextFile(const std::string& path, const std::string& purpose);

// Writes text to a file through a temporary and a rename, so that a reader
// never sees half a file; throws naming the path on failure.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace baxter
