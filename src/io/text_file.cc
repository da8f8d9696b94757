#include "io/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace baxter {

void requireRegularFile(const std::string& path, const std::string& purpose, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) throw std::runtime_error(path + ": no such " + purpose + " file");
  if (fs::is_directory(status)) throw std::runtime_error(path + ": is a folder, not a " + purpose + " file");
  if (!fs::is_regular_file(status)) {
    throw std::runtime_error(path + ": is not a regular file (a FIFO, a socket or a device); the " + purpose +
                             " must be a file");
  }
  const std::uintmax_t size = fs::file_size(path, error);
  if (!error && size > max_bytes) {
    throw std::runtime_error(path + ": " + std::to_string(size) + " bytes is too large for a " + purpose +
                             " (at most " + std::to_string(max_bytes) + ")");
  }
}

std::string readTextFile(const std::string& path, const std::string& purpose) {
  requireRegularFile(path, purpose);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(path + ": cannot read the " + purpose + " (" + std::strerror(errno) + ")");
  }
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed (" + std::strerror(errno) + ")");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot move the written file into place (" + std::strerror(errno) +
                             ")");
  }
}

}  // namespace baxter
