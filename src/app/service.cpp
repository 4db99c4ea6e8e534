#include "service.h"

#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#ifdef BODYNAV_HAVE_LIBSYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace bodynav::app {

bool notifyBuiltin(const std::string& path, const std::string& message) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof(addr.sun_path) || (path[0] != '/' && path[0] != '@'))
    return false;
  std::memcpy(addr.sun_path, path.data(), path.size());
  if (path[0] == '@') addr.sun_path[0] = '\0';
  const socklen_t len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size());
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const ssize_t n = ::sendto(fd, message.data(), message.size(), MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&addr), len);
  ::close(fd);
  return n == static_cast<ssize_t>(message.size());
}

ServiceNotifier::ServiceNotifier() {
  if (const char* s = std::getenv("NOTIFY_SOCKET"); s && *s) socket_ = s;
#ifdef BODYNAV_HAVE_LIBSYSTEMD
  uint64_t us = 0;
  if (sd_watchdog_enabled(0, &us) > 0) watchdog_us_ = static_cast<int64_t>(us);
#else
  // As sd_watchdog_enabled(): WATCHDOG_USEC, for this process when WATCHDOG_PID names one.
  const char* us = std::getenv("WATCHDOG_USEC");
  const char* pid = std::getenv("WATCHDOG_PID");
  if (us && *us && (!pid || !*pid || std::strtol(pid, nullptr, 10) == ::getpid())) {
    char* end = nullptr;
    const long long v = std::strtoll(us, &end, 10);
    if (*end == '\0' && v > 0) watchdog_us_ = v;
  }
#endif
}

const char* ServiceNotifier::backend() {
#ifdef BODYNAV_HAVE_LIBSYSTEMD
  return "libsystemd";
#else
  return "built-in";
#endif
}

void ServiceNotifier::send(const std::string& message) {
  if (socket_.empty()) return;
#ifdef BODYNAV_HAVE_LIBSYSTEMD
  (void)sd_notify(0, message.c_str());
#else
  // Errors are ignored, as sd_notify() callers do: the service runs whether or not it is heard.
  (void)notifyBuiltin(socket_, message);
#endif
}

int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

bool logToJournal() {
  static const bool journal = [] {
    const char* s = std::getenv("JOURNAL_STREAM");
    return s && *s;
  }();
  return journal;
}

void logLine(LogPriority priority, const char* format, ...) {
  char text[1024];
  va_list ap;
  va_start(ap, format);
  std::vsnprintf(text, sizeof text, format, ap);
  va_end(ap);
  if (logToJournal())
    std::fprintf(stderr, "<%d>bodynav: %s\n", static_cast<int>(priority), text);
  else
    std::fprintf(stderr, "bodynav: %s\n", text);
}

}  // namespace bodynav::app
