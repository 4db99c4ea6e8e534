// The control socket: a Unix stream socket (e.g. /run/bodynav/control, mode 0660) on which a
// sighted helper or a phone app sends one-line requests and gets one-line replies ("ok ..." or
// "error ..."). It never blocks: `bodynav run` polls it once per frame, in the frame loop's own
// thread, so requests reach the navigator between frames and nothing else touches it.
//
// Protocol (ASCII lines ending in '\n'; at most kMaxRequestBytes each):
//   status          ok mode M nodes N marked K frames F misses D
//   mode            ok M                      (idle, train, record or guide)
//   mark NAME       ok marked NAME at node I  (NAME: 1-32 of [A-Za-z0-9_.-])
//   goto PLACE      ok guiding to PLACE (node I)
//   places          ok N NAME...
//   help            ok verbs: ...
// Anything else (unknown verbs, bad names, control characters, over-long lines) is answered with
// one "error ..." line and the connection keeps being served.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bodynav/common/result.h"

namespace bodynav::app {

constexpr size_t kMaxRequestBytes = 256;
constexpr size_t kMaxControlClients = 8;
constexpr size_t kMaxPlaceNameBytes = 32;

// A place name as the protocol accepts it: 1-32 of [A-Za-z0-9_.-].
bool validPlaceName(const std::string& name);

// A request line split into its verb and argument words, or the error line to send back.
struct ControlRequest {
  std::string verb;
  std::vector<std::string> args;
};
Result<ControlRequest> parseControlRequest(const std::string& line);

class ControlServer {
 public:
  using Handler = std::function<std::string(const ControlRequest&)>;

  // Listens on PATH (a stale socket left by a crash is replaced; a live one is an error) with mode
  // 0660. The folder must exist.
  static Result<std::unique_ptr<ControlServer>> listen(const std::string& path);
  ~ControlServer();  // closes the clients and removes the socket file
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // Accepts waiting clients, reads what they sent and answers each complete line through `handle`
  // (valid requests) or with an error line. Never blocks. `now_ns`: monotonic time, for idle
  // clients (dropped after kIdleNs).
  void poll(const Handler& handle, int64_t now_ns);

  const std::string& path() const { return path_; }
  size_t clients() const { return clients_.size(); }

  static constexpr int64_t kIdleNs = 60'000'000'000LL;

 private:
  struct Client {
    int fd = -1;
    std::string in;
    bool discarding = false;  // inside an over-long line: skip up to its end
    int64_t last_ns = 0;
  };
  ControlServer(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  bool serve(Client& c, const Handler& handle);  // false: drop the client
  static bool reply(int fd, const std::string& line);

  int fd_;
  std::string path_;
  std::vector<Client> clients_;
};

class Navigator;
// What `bodynav run` answers to a valid request, from its navigator and loop counters.
std::string answerControl(Navigator& nav, const ControlRequest& request, size_t frames,
                          size_t deadline_misses);

// The `bodynav ctl` side: sends one request line and returns the reply line.
Result<std::string> controlRequest(const std::string& socket_path, const std::string& line,
                                   int timeout_ms);

}  // namespace bodynav::app
