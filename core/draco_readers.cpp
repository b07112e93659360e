// Raw Draco bitstreams (.drc) through Draco's own decoder, run in a child process that is killed
// when it runs out of time.
#include <draco/compression/decode.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>

#include "core/draco_convert.h"
#include "core/draco_mesh_wire.h"
#include "core/mesh_readers.h"

namespace jt {
namespace {

std::string one_line(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '\n' || c == '\r') ? ' ' : c;
  if (out.size() > 200) out = out.substr(0, 200) + "...";
  return out;
}

// Draco's message when it rejects the stream, "" when it decodes into `mesh`.
std::string draco_decode(std::string_view bytes, std::unique_ptr<draco::Mesh>& mesh) {
  try {
    draco::DecoderBuffer buffer;
    buffer.Init(bytes.data(), bytes.size());
    draco::Decoder decoder;
    auto result = decoder.DecodeMeshFromBuffer(&buffer);
    if (!result.ok()) {
      const std::string message = result.status().error_msg_string();
      return message.empty() ? "Draco reported an error without a message" : message;
    }
    if (!result.value()) return "no mesh";
    mesh = std::move(result).value();
    return "";
  } catch (const std::exception& e) {  // bad_alloc from a count in the stream
    return e.what()[0] ? e.what() : "exception without a message";
  }
}

pid_t wait_child(pid_t pid, int* status) {
  pid_t r;
  while ((r = waitpid(pid, status, 0)) < 0 && errno == EINTR) {
  }
  return r;
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// The child's whole output, into the reply file: 'M' and the decoded mesh, or 'E' and Draco's reason.
// The tag is written on its own so that the mesh's bytes are not copied once more behind it.
[[noreturn]] void decode_in_child_and_exit(std::string_view bytes, int reply_fd) {
  char tag = 'E';
  std::string body;
  try {
    std::unique_ptr<draco::Mesh> mesh;
    body = draco_decode(bytes, mesh);
    if (body.empty()) {
      body = draco_mesh_to_wire(*mesh);
      tag = 'M';
    }
  } catch (const std::exception& e) {
    tag = 'E';
    body = e.what();
  }
  // _exit: the parent's atexit handlers and buffered streams are not the child's to run.
  _exit(write_all(reply_fd, std::string_view(&tag, 1)) && write_all(reply_fd, body) ? 0 : 1);
}

// Waits until `fd` is readable or `limit` has passed; false on time-out.
bool readable_within(int fd, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()) + 1);
    if (ready > 0) return true;
    if (ready < 0 && errno != EINTR) return false;
  }
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// The reply file's bytes, mapped read-only for as long as this lives.
class MappedReply {
 public:
  explicit MappedReply(int fd) {
    struct stat st;
    if (fstat(fd, &st) != 0 || st.st_size <= 0) return;
    void* at = mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (at == MAP_FAILED) return;
    data_ = static_cast<const char*>(at);
    size_ = static_cast<std::size_t>(st.st_size);
  }
  MappedReply(const MappedReply&) = delete;
  MappedReply& operator=(const MappedReply&) = delete;
  ~MappedReply() {
    if (data_) munmap(const_cast<char*>(data_), size_);
  }
  std::string_view bytes() const { return {data_ ? data_ : "", size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

// Draco trusts some counts in the stream: a 258-byte file found by fuzzing makes it allocate
// 256 MB and loop ~2^31 times. A thread cannot be stopped, and every abandoned one kept its memory
// and CPU, which piled up when one process read many files (batch, fuzzing). A child process is
// killed on time, and a crash inside Draco takes only the child down. The mesh comes back through
// a memory file rather than a pipe: on this machine a pipe moved igea's 5.4 MB in 30-50 ms.
std::unique_ptr<draco::Mesh> decode_in_child(std::string_view bytes, const std::string& name,
                                             std::chrono::milliseconds limit) {
  auto fail = [&](const std::string& why) -> std::unique_ptr<draco::Mesh> {
    throw MeshIoError(name + ": " + one_line(why));
  };
  const Descriptor reply(memfd_create("jodtune-draco-reply", MFD_CLOEXEC));
  if (reply.get() < 0)
    return fail(std::string("cannot create the Draco reply buffer: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) return fail(std::string("cannot start the Draco decoding process: ") + std::strerror(errno));
  if (pid == 0) decode_in_child_and_exit(bytes, reply.get());

  // (glibc 2.36's <sys/pidfd.h> lacks C++ linkage, hence the raw system call.)
  // A child that has exited stays ours until reaped, so neither the watch nor the kill can reach
  // another process.
  const Descriptor exit_watch(static_cast<int>(syscall(SYS_pidfd_open, pid, 0)));
  const int watch_error = errno;
  const bool finished = exit_watch.get() >= 0 && readable_within(exit_watch.get(), limit);
  if (!finished) kill(pid, SIGKILL);
  int status = 0;
  if (wait_child(pid, &status) != pid)
    return fail(std::string("lost the Draco decoding process: ") + std::strerror(errno));
  if (exit_watch.get() < 0)
    return fail(std::string("cannot watch the Draco decoding process: ") + std::strerror(watch_error));
  if (!finished)
    return fail("Draco decoding did not finish within " +
                std::to_string(limit.count() / 1000.0).substr(0, 4) + " s (malformed bitstream)");
  if (WIFSIGNALED(status))
    return fail("Draco's decoder crashed on this stream (signal " + std::to_string(WTERMSIG(status)) + ")");
  const MappedReply mapped(reply.get());
  const std::string_view answer = mapped.bytes();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || answer.empty())
    return fail("the Draco decoding process ended without a result");
  if (answer[0] == 'E') return fail("Draco decode failed: " + std::string(answer.substr(1)));
  if (answer[0] != 'M') return fail("the Draco decoding process sent an unknown reply");
  return draco_mesh_from_wire(answer.substr(1), name);
}

}  // namespace

std::unique_ptr<draco::Mesh> decode_draco_mesh(std::string_view bytes, const std::string& name) {
  return decode_in_child(bytes, name,
                         std::chrono::milliseconds(2000 + static_cast<long long>(bytes.size() / 2000)));
}

Mesh read_drc(std::string_view bytes, const std::string& name, CleanReport&) {
  if (bytes.size() < 5 || std::memcmp(bytes.data(), "DRACO", 5) != 0)
    throw MeshIoError(name + ": byte 0: expected the 'DRACO' signature of a .drc file");
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) throw MeshIoError(name + ": Draco header: " + one_line(type.status().error_msg_string()));
  if (type.value() != draco::TRIANGULAR_MESH)
    throw MeshIoError(name + ": Draco file holds a point cloud, not a triangle mesh");
  const std::unique_ptr<draco::Mesh> dm = decode_draco_mesh(bytes, name);
  if (dm->num_faces() == 0) throw MeshIoError(name + ": Draco mesh has no triangles");
  return from_draco_mesh(*dm, name);
}

}  // namespace jt
