// `bodynav run` as a systemd service: readiness, watchdog and status notifications (the sd_notify
// protocol: datagrams to $NOTIFY_SOCKET), the frame loop's health that gates the watchdog pings,
// and log lines with journal priority prefixes when stderr goes to the journal.
//
// libsystemd's sd_notify() is used where it was found at build time (BODYNAV_HAVE_LIBSYSTEMD);
// otherwise a built-in sender speaks the same documented protocol, so the unit works either way.
#pragma once

#include <cstdint>
#include <string>

namespace bodynav::app {

class ServiceNotifier {
 public:
  // Reads NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID from the environment.
  ServiceNotifier();

  bool active() const { return !socket_.empty(); }     // started with a notify socket
  int64_t watchdogUs() const { return watchdog_us_; }  // 0: no watchdog for this process
  static const char* backend();                        // "libsystemd" or "built-in"

  void ready(const std::string& status) { send("READY=1\nSTATUS=" + status); }
  void status(const std::string& status) { send("STATUS=" + status); }
  void watchdog() { send("WATCHDOG=1"); }
  void stopping(const std::string& status) { send("STOPPING=1\nSTATUS=" + status); }

 private:
  void send(const std::string& message);
  std::string socket_;
  int64_t watchdog_us_ = 0;
};

// Whether the frame loop is healthy enough to ping the watchdog: a frame was processed since the
// last ping and no longer ago than `stale_ns` (a few frame periods). Pings are due every half
// watchdog interval. Times are real (monotonic) nanoseconds, whatever the board's clock is.
class LoopHealth {
 public:
  LoopHealth(int64_t watchdog_ns, int64_t stale_ns, int64_t now_ns)
      : interval_ns_(watchdog_ns / 2), stale_ns_(stale_ns), last_ping_ns_(now_ns) {}
  void frameDone(int64_t now_ns) {
    last_frame_ns_ = now_ns;
    frames_since_ping_ = true;
  }
  bool healthy(int64_t now_ns) const {
    return frames_since_ping_ && last_frame_ns_ >= 0 && now_ns - last_frame_ns_ <= stale_ns_;
  }
  // True when a ping is due and the loop is healthy; then counts the ping as sent.
  bool pingDue(int64_t now_ns) {
    if (interval_ns_ <= 0 || now_ns - last_ping_ns_ < interval_ns_ || !healthy(now_ns))
      return false;
    last_ping_ns_ = now_ns;
    frames_since_ping_ = false;
    return true;
  }

 private:
  int64_t interval_ns_, stale_ns_;
  int64_t last_ping_ns_;
  int64_t last_frame_ns_ = -1;
  bool frames_since_ping_ = false;
};

// The protocol without libsystemd: MESSAGE as one datagram to the AF_UNIX socket PATH (a file
// path, or an abstract name when it starts with '@'). False when it could not be sent.
bool notifyBuiltin(const std::string& path, const std::string& message);

// Real monotonic time in nanoseconds (for the watchdog, not the board's clock).
int64_t monotonicNs();

// Log priorities (syslog numbers, as the journal reads them from a "<N>" line prefix).
enum class LogPriority : int { Err = 3, Warning = 4, Notice = 5, Info = 6 };

// One log line on stderr: "bodynav: TEXT", prefixed with "<N>" when stderr is the journal
// ($JOURNAL_STREAM set), plain otherwise.
void logLine(LogPriority priority, const char* format, ...) __attribute__((format(printf, 2, 3)));

// Whether stderr is connected to the journal (systemd sets JOURNAL_STREAM for the service).
bool logToJournal();

}  // namespace bodynav::app
