// Files and standard streams (io.h).
#include "io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace vecsym {
namespace {

Expected<std::string> read_stream(std::FILE* f, const std::string& name, std::size_t max_bytes) {
  const std::size_t limit = max_bytes + 1;
  std::string bytes;
  char buffer[1 << 16];
  while (true) {
    std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
    bytes.append(buffer, n);
    if (bytes.size() > limit) {
      bytes.resize(limit);
      break;
    }
    if (n < sizeof buffer) {
      if (std::ferror(f)) return Error{name + ": " + std::strerror(errno)};
      break;
    }
  }
  return bytes;
}

}  // namespace

Expected<std::string> read_input(const std::string& path, std::size_t max_bytes) {
  if (path.empty() || path == "-") return read_stream(stdin, "standard input", max_bytes);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return Error{path + ": " + std::strerror(errno)};
  auto result = read_stream(f, path, max_bytes);
  std::fclose(f);
  return result;
}

Expected<bool> write_file(const std::string& path, std::string_view bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Error{path + ": " + std::strerror(errno)};
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  int saved = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) return Error{path + ": " + std::strerror(saved ? saved : EIO)};
  return true;
}

bool write_stdout(std::string_view bytes) {
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), stdout) == bytes.size();
  return (std::fflush(stdout) == 0) && ok;
}

std::string error_line(const Error& error) {
  std::string line = "vecsym: " + error.message_;
  if (error.line_ > 0) {
    line += " (line " + std::to_string(error.line_);
    if (error.column_ > 0) line += ", column " + std::to_string(error.column_);
    line += ")";
  }
  // One line, whatever the message holds.
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line;
}

void print_stderr_line(const std::string& line) {
  std::fputs(line.c_str(), stderr);
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace vecsym
