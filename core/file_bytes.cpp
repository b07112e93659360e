#include "core/file_bytes.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "core/mesh_io.h"

namespace jt {

std::string read_file_bytes(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw MeshIoError(path + ": cannot open: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw MeshIoError(path + ": is a directory, not a mesh file");
  if (!S_ISREG(st.st_mode)) throw MeshIoError(path + ": not a regular file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw MeshIoError(path + ": cannot open: " + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  const std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), f);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed || got != bytes.size())
    throw MeshIoError(path + ": read error after " + std::to_string(got) + " of " +
                      std::to_string(bytes.size()) + " bytes");
  return bytes;
}

namespace {
// A hidden name beside `target` that no other process picks: .<name>.<tag><pid>-<random>.
std::filesystem::path hidden_sibling(const std::filesystem::path& target, const char* tag) {
  std::random_device rd;
  return target.parent_path() / ("." + target.filename().string() + "." + tag + std::to_string(::getpid()) +
                                 "-" + std::to_string(rd() & 0xffffff));
}
}  // namespace

void check_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.filename().empty()) throw MeshIoError(path + ": not a file name");
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw MeshIoError(path + ": cannot write: it is a folder");
  const fs::path probe = hidden_sibling(target, "probe");
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw MeshIoError(path + ": cannot write: " + std::strerror(errno));
  std::fclose(f);
  std::remove(probe.c_str());
}

void check_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw MeshIoError(dir + ": cannot create folder: " + ec.message());
  check_output_path((std::filesystem::path(dir) / "probe").string());
}

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& fill) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.filename().empty()) throw MeshIoError(path + ": not a file name");
  const fs::path temp = hidden_sibling(target, "tmp");
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw MeshIoError(path + ": cannot write: " + std::strerror(errno));
  try {
    fill(f);
    if (std::fflush(f) != 0 || std::ferror(f))
      throw MeshIoError(path + ": write failed: " + std::strerror(errno));
  } catch (...) {
    std::fclose(f);
    std::remove(temp.c_str());
    throw;
  }
  if (std::fclose(f) != 0) {
    std::remove(temp.c_str());
    throw MeshIoError(path + ": write failed: " + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw MeshIoError(path + ": cannot rename the temporary file into place: " + ec.message());
  }
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  write_file_atomically(path, [&](std::FILE* f) {
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size())
      throw MeshIoError(path + ": write failed: " + std::strerror(errno));
  });
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace jt
