// Reading and writing whole files, with errors that name the file.
#pragma once

#include <string>

namespace kw {

// Returns the file's bytes; throws InputError naming the file if it cannot be read or is larger
// than max_bytes (a guard against absurd inputs).
std::string read_text_file(const std::string& path, size_t max_bytes = size_t{1} << 30);

// Writes atomically: to a temporary file beside path, flushed, then renamed over path, so a reader
// (or a crash) sees either the old file or the new one, never a partial one. Throws InputError.
void write_file_atomic(const std::string& path, const std::string& contents);

// Creates the folder that will hold `path` (and its parents) if needed; throws InputError naming
// path if it cannot (e.g. a parent is a file, or no permission).
void create_parent_folder(const std::string& path);

}  // namespace kw
