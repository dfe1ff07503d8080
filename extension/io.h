#pragma once
/// The executable's only contact with files and standard streams: read the whole input, write a
/// whole output, print the one error line. Output is built in memory first and written in one
/// go, so that a failure never leaves half a document on stdout.
#include <string>
#include <string_view>

#include "vecsym/error.h"

namespace vecsym {

/// The bytes of `path`, or of stdin when `path` is empty or "-": at most `max_bytes` + 1, so that
/// the loader's own limit (LoadOptions::max_bytes_) sees the input is too large without reading
/// all of it.
Expected<std::string> read_input(const std::string& path, std::size_t max_bytes);

/// Write `bytes` to `path` (replacing it). An Error says why not.
Expected<bool> write_file(const std::string& path, std::string_view bytes);

/// Write `bytes` to stdout and flush; false when the write failed.
bool write_stdout(std::string_view bytes);

/// "vecsym: <message> (line L, column C)" — the position only when known; always one line.
std::string error_line(const Error& error);

/// Print one line to stderr (the only stderr output on failure, or --verbose on success).
void print_stderr_line(const std::string& line);

}  // namespace vecsym
