// Whole-file reads and crash-safe writes shared by the readers and writers.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace jt {

// The file's bytes. Throws MeshIoError naming the file when it is missing, a directory, unreadable
// or not a regular file.
std::string read_file_bytes(const std::string& path);

// Writes through `fill` to a temporary name in the same folder, then renames over `path`, so
// readers never see a partial file. Any failure (including an exception from `fill`) removes the
// temporary file and throws MeshIoError.
void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& fill);
// Convenience: the whole content at once.
void write_file_atomically(const std::string& path, const std::string& bytes);

// Fails now, with the message write_file_atomically() would give at the end ("<path>: cannot
// write: <reason>"), when `path` could not be written: its folder is missing or not writable, or it
// names a folder. Commands call it for every output before any long work. Leaves nothing behind.
void check_output_path(const std::string& path);
// The same for an output folder, which is created when missing.
void check_output_dir(const std::string& dir);

// Lower-case extension without the dot ("obj"); empty when there is none.
std::string lower_extension(const std::string& path);

}  // namespace jt
