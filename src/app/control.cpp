#include "control.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace bodynav::app {

namespace {

std::string errnoText(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

Result<sockaddr_un> socketAddress(const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof(addr.sun_path))
    return makeError("control socket path '" + path + "' is empty or longer than " +
                     std::to_string(sizeof(addr.sun_path) - 1) + " bytes");
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  return addr;
}

bool printable(const std::string& s) {
  for (const unsigned char c : s)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

}  // namespace

bool validPlaceName(const std::string& name) {
  if (name.empty() || name.size() > kMaxPlaceNameBytes) return false;
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
          c == '.' || c == '-'))
      return false;
  return true;
}

Result<ControlRequest> parseControlRequest(const std::string& line) {
  if (line.size() > kMaxRequestBytes)
    return makeError("request longer than " + std::to_string(kMaxRequestBytes) + " bytes");
  if (!printable(line)) return makeError("request holds a byte outside printable ASCII");
  ControlRequest r;
  size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() && line[pos] == ' ') ++pos;
    if (pos >= line.size()) break;
    const size_t end = line.find(' ', pos);
    std::string word = line.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (r.verb.empty())
      r.verb = std::move(word);
    else
      r.args.push_back(std::move(word));
    pos = end == std::string::npos ? line.size() : end;
  }
  if (r.verb.empty()) return makeError("empty request (try help)");
  struct Verb {
    const char* name;
    size_t args;
  };
  static constexpr Verb kVerbs[] = {{"status", 0}, {"mode", 0},   {"mark", 1},
                                    {"goto", 1},   {"places", 0}, {"help", 0}};
  for (const auto& v : kVerbs) {
    if (r.verb != v.name) continue;
    if (r.args.size() != v.args)
      return makeError(r.verb + " takes " + std::to_string(v.args) + " argument" +
                       (v.args == 1 ? "" : "s") + ", got " + std::to_string(r.args.size()));
    if (v.args == 1 && !validPlaceName(r.args[0]))
      return makeError("'" + r.args[0] + "' is not a place name (1-" +
                       std::to_string(kMaxPlaceNameBytes) + " of A-Z a-z 0-9 _ . -)");
    return r;
  }
  return makeError("unknown verb '" + r.verb.substr(0, 32) + "' (try help)");
}

Result<std::unique_ptr<ControlServer>> ControlServer::listen(const std::string& path) {
  auto addr = socketAddress(path);
  if (!addr) return makeError(addr.message());
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) return makeError(path + ": exists and is not a socket");
    // A socket someone still accepts on belongs to a running instance; else it is stale.
    const int probe = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (probe < 0) return makeError(errnoText("socket"));
    const bool live = ::connect(probe, reinterpret_cast<const sockaddr*>(&addr.value()),
                                sizeof(sockaddr_un)) == 0;
    ::close(probe);
    if (live) return makeError(path + ": another bodynav is listening there");
    if (::unlink(path.c_str()) != 0) return makeError(errnoText(path + ": cannot remove"));
  }
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return makeError(errnoText("socket"));
  // Created without group/other access, then opened to the group: no window with a wider mode.
  const mode_t old = ::umask(0177);
  const int b = ::bind(fd, reinterpret_cast<const sockaddr*>(&addr.value()), sizeof(sockaddr_un));
  ::umask(old);
  if (b != 0) {
    const std::string e = errnoText(path + ": cannot listen");
    ::close(fd);
    return makeError(e);
  }
  if (::chmod(path.c_str(), 0660) != 0 || ::listen(fd, 4) != 0) {
    const std::string e = errnoText(path);
    ::close(fd);
    ::unlink(path.c_str());
    return makeError(e);
  }
  return std::unique_ptr<ControlServer>(new ControlServer(fd, path));
}

ControlServer::~ControlServer() {
  for (auto& c : clients_) ::close(c.fd);
  ::close(fd_);
  ::unlink(path_.c_str());
}

bool ControlServer::reply(int fd, const std::string& line) {
  const std::string out = line + "\n";
  // Replies are short: a client that does not read them (full buffer) is dropped, never waited on.
  const ssize_t n = ::send(fd, out.data(), out.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  return n == static_cast<ssize_t>(out.size());
}

bool ControlServer::serve(Client& c, const Handler& handle) {
  char buf[512];
  // A bounded amount per client and frame, so a flooding client cannot hold up the frame loop.
  for (int reads = 0; reads < 8; ++reads) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0) return false;  // closed
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      if (errno == EINTR) continue;
      return false;
    }
    c.in.append(buf, static_cast<size_t>(n));
    size_t nl;
    while ((nl = c.in.find('\n')) != std::string::npos) {
      std::string line = c.in.substr(0, nl);
      c.in.erase(0, nl + 1);
      if (c.discarding) {  // the tail of an over-long line, already answered
        c.discarding = false;
        continue;
      }
      if (!line.empty() && line.back() == '\r') line.pop_back();
      auto req = parseControlRequest(line);
      if (!reply(c.fd, req ? handle(req.value()) : "error " + req.message())) return false;
    }
    if (c.in.size() > kMaxRequestBytes) {
      if (!c.discarding &&
          !reply(c.fd, "error request longer than " + std::to_string(kMaxRequestBytes) + " bytes"))
        return false;
      c.discarding = true;
      c.in.clear();
    }
  }
  return true;
}

void ControlServer::poll(const Handler& handle, int64_t now_ns) {
  for (;;) {
    const int cfd = ::accept4(fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (cfd < 0) break;
    if (clients_.size() >= kMaxControlClients) {
      reply(cfd, "error busy: " + std::to_string(kMaxControlClients) + " clients connected");
      ::close(cfd);
      continue;
    }
    clients_.push_back({cfd, {}, false, now_ns});
  }
  for (size_t i = 0; i < clients_.size();) {
    Client& c = clients_[i];
    pollfd p{c.fd, POLLIN, 0};
    const bool readable = ::poll(&p, 1, 0) > 0;
    bool keep = true;
    if (readable) {
      c.last_ns = now_ns;
      keep = serve(c, handle);
    } else if (now_ns - c.last_ns > kIdleNs) {
      keep = false;
    }
    if (keep) {
      ++i;
    } else {
      ::close(c.fd);
      clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
}

Result<std::string> controlRequest(const std::string& socket_path, const std::string& line,
                                   int timeout_ms) {
  auto addr = socketAddress(socket_path);
  if (!addr) return makeError(addr.message());
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return makeError(errnoText("socket"));
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr.value()), sizeof(sockaddr_un)) != 0) {
    const std::string e = errnoText(socket_path);
    ::close(fd);
    return makeError(e + " (is bodynav run listening there?)");
  }
  const std::string out = line + "\n";
  if (::send(fd, out.data(), out.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(out.size())) {
    const std::string e = errnoText(socket_path + ": send");
    ::close(fd);
    return makeError(e);
  }
  std::string in;
  char buf[512];
  while (in.find('\n') == std::string::npos) {
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    if (r == 0) {
      ::close(fd);
      return makeError(socket_path + ": no reply within " + std::to_string(timeout_ms) + " ms");
    }
    const ssize_t n = r > 0 ? ::recv(fd, buf, sizeof buf, 0) : -1;
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      ::close(fd);
      return makeError(socket_path + ": connection closed without a reply");
    }
    in.append(buf, static_cast<size_t>(n));
  }
  ::close(fd);
  return in.substr(0, in.find('\n'));
}

}  // namespace bodynav::app
