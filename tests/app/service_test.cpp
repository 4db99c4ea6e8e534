// The service pieces of `bodynav run` on their own: the watchdog's health rule, the built-in
// notify sender (used where libsystemd is not), and control-request validation.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "control.h"
#include "service.h"

using namespace bodynav::app;

namespace {
constexpr int64_t kMs = 1'000'000;
}

TEST(LoopHealth, PingsEveryHalfIntervalWhileFramesCome) {
  LoopHealth h(1000 * kMs, 300 * kMs, 0);
  h.frameDone(100 * kMs);
  EXPECT_FALSE(h.pingDue(100 * kMs));  // not due before half the interval
  h.frameDone(500 * kMs);
  EXPECT_TRUE(h.pingDue(500 * kMs));
  EXPECT_FALSE(h.pingDue(600 * kMs));  // just pinged
  h.frameDone(1000 * kMs);
  EXPECT_TRUE(h.pingDue(1000 * kMs));
}

TEST(LoopHealth, NoPingWithoutANewFrame) {
  LoopHealth h(1000 * kMs, 300 * kMs, 0);
  h.frameDone(500 * kMs);
  EXPECT_TRUE(h.pingDue(500 * kMs));
  EXPECT_FALSE(h.pingDue(1100 * kMs));  // due, but no frame since the last ping
  h.frameDone(1200 * kMs);
  EXPECT_TRUE(h.pingDue(1200 * kMs));
}

TEST(LoopHealth, NoPingWhenTheLastFrameIsStale) {
  LoopHealth h(1000 * kMs, 300 * kMs, 0);
  h.frameDone(100 * kMs);
  EXPECT_FALSE(h.healthy(500 * kMs));  // 400 ms since the frame > 300 ms
  EXPECT_FALSE(h.pingDue(500 * kMs));
}

TEST(LoopHealth, NoWatchdogNoPings) {
  LoopHealth h(0, 300 * kMs, 0);
  h.frameDone(100 * kMs);
  EXPECT_FALSE(h.pingDue(10'000 * kMs));
}

TEST(NotifyBuiltin, SendsOneDatagram) {
  const std::string path = testing::TempDir() + "/bodynav-notify-" + std::to_string(::getpid());
  ::unlink(path.c_str());
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof addr.sun_path);
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_TRUE(notifyBuiltin(path, "READY=1\nSTATUS=up"));
  char buf[64] = {};
  const ssize_t n = ::recv(fd, buf, sizeof buf - 1, MSG_DONTWAIT);
  EXPECT_EQ(std::string(buf, n > 0 ? static_cast<size_t>(n) : 0), "READY=1\nSTATUS=up");
  ::close(fd);
  ::unlink(path.c_str());
  EXPECT_FALSE(notifyBuiltin(path, "WATCHDOG=1"));  // nobody listens any more
  EXPECT_FALSE(notifyBuiltin("relative/path", "WATCHDOG=1"));
  EXPECT_FALSE(notifyBuiltin("", "WATCHDOG=1"));
}

TEST(ControlRequest, ParsesVerbsAndArguments) {
  auto r = parseControlRequest("  goto   kitchen ");
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->verb, "goto");
  ASSERT_EQ(r->args.size(), 1u);
  EXPECT_EQ(r->args[0], "kitchen");
  EXPECT_TRUE(parseControlRequest("status"));
  EXPECT_TRUE(parseControlRequest("mark front-door_2.b"));
}

TEST(ControlRequest, RejectsBadRequestsWithAReason) {
  EXPECT_EQ(parseControlRequest("").message(), "empty request (try help)");
  EXPECT_EQ(parseControlRequest("reboot").message(), "unknown verb 'reboot' (try help)");
  EXPECT_EQ(parseControlRequest("places all").message(), "places takes 0 arguments, got 1");
  EXPECT_EQ(parseControlRequest("goto a b").message(), "goto takes 1 argument, got 2");
  EXPECT_EQ(parseControlRequest("mark a;rm").message(),
            "'a;rm' is not a place name (1-32 of A-Z a-z 0-9 _ . -)");
  EXPECT_EQ(parseControlRequest("mark a\tb").message(),
            "request holds a byte outside printable ASCII");
  EXPECT_EQ(parseControlRequest(std::string(257, 'x')).message(), "request longer than 256 bytes");
  EXPECT_TRUE(validPlaceName(std::string(32, 'a')));
  EXPECT_FALSE(validPlaceName(std::string(33, 'a')));
}
