// bodynav ctl: the control socket's client, and what `bodynav run` answers on it.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "args.h"
#include "commands.h"
#include "control.h"
#include "navigator.h"

namespace bodynav::app {

namespace {

const char* kCtlHelp =
    "usage: bodynav ctl [--socket PATH] [--timeout-ms N] VERB [ARG]\n"
    "Sends one request to a running `bodynav run` and prints its reply; exits 0 on \"ok\", 1 on\n"
    "\"error\". Socket: --socket, else $BODYNAV_CONTROL, else /run/bodynav/control.\n"
    "Verbs: status, mode, mark NAME, goto PLACE, places, help (NAME: 1-32 of A-Z a-z 0-9 _ . -).\n";

}  // namespace

std::string answerControl(Navigator& nav, const ControlRequest& r, size_t frames,
                          size_t deadline_misses) {
  const auto& nodes = nav.graph().nodes();
  if (r.verb == "status") {
    const auto marked = std::count_if(nodes.begin(), nodes.end(),
                                      [](const core::Node& n) { return !n.mark.empty(); });
    return "ok mode " + std::string(modeName(nav.mode())) + " nodes " +
           std::to_string(nav.graph().size()) + " marked " + std::to_string(marked) + " frames " +
           std::to_string(frames) + " misses " + std::to_string(deadline_misses);
  }
  if (r.verb == "mode") return "ok " + std::string(modeName(nav.mode()));
  if (r.verb == "places") {
    std::string out;
    size_t n = 0;
    for (const auto& node : nodes)
      if (!node.mark.empty()) {
        out += " " + node.mark;
        ++n;
      }
    return "ok " + std::to_string(n) + out;
  }
  if (r.verb == "mark") {
    if (nav.graph().size() == 0) return "error nothing recorded yet: no node to mark";
    if (nav.graph().findMark(r.args[0]) != core::kNoNode)
      return "error place '" + r.args[0] + "' exists already";
    nav.mark(r.args[0]);
    return "ok marked " + r.args[0] + " at node " + std::to_string(nav.graph().last());
  }
  if (r.verb == "goto") {
    const uint32_t goal = nav.graph().findMark(r.args[0]);
    if (goal == core::kNoNode) return "error no place named '" + r.args[0] + "' (see places)";
    if (auto s = nav.guideTo(goal, core::kNoNode); !s) return "error " + s.message();
    return "ok guiding to " + r.args[0] + " (node " + std::to_string(goal) + ")";
  }
  if (r.verb == "help") return "ok verbs: status, mode, mark NAME, goto PLACE, places, help";
  return "error unknown verb '" + r.verb + "'";  // parseControlRequest admits only the above
}

int cmdCtl(int argc, char** argv, int first) {
  auto args = Args::parse(argc, argv, first, {"socket", "timeout-ms"}, {"help"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kCtlHelp, stdout);
    return 0;
  }
  if (a.positional().empty()) return fail("ctl needs a verb (see --help)");
  std::string socket = a.get("socket");
  if (socket.empty()) {
    const char* env = std::getenv("BODYNAV_CONTROL");
    socket = env && *env ? env : "/run/bodynav/control";
  }
  long timeout_ms = 5000;
  if (a.has("timeout-ms")) {
    auto t = parseInteger("--timeout-ms", a.get("timeout-ms"), 1, 600000);
    if (!t) return fail(t.message());
    timeout_ms = t.value();
  }
  std::string line;
  for (const auto& w : a.positional()) line += (line.empty() ? "" : " ") + w;
  // The server validates too; checking here gives a clear local error without a round trip.
  if (auto req = parseControlRequest(line); !req) return fail(req.message());
  auto reply = controlRequest(socket, line, static_cast<int>(timeout_ms));
  if (!reply) return fail(reply.message());
  std::printf("%s\n", reply->c_str());
  return reply->rfind("ok", 0) == 0 ? 0 : 1;
}

}  // namespace bodynav::app
