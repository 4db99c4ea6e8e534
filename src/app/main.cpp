// bodynav: the wearable navigator's single executable (device service, tools and simulation).
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.h"

namespace {

const char* kHelp =
    "usage: bodynav COMMAND [options]   (bodynav COMMAND --help for each)\n"
    "\n"
    "Simulation:\n"
    "  sim walk     walk a simulated person through a world and record the cameras' frames\n"
    "  sim render   render one frame set at a given pose\n"
    "  sim run      closed loop: train the rig, record a route, guide a simulated person home\n"
    "  sim batch    many sim runs (worlds × scenarios × seeds) on all cores, with a summary\n"
    "  sim compare  two batches run by run: runs won and lost, with the sign test on them\n"
    "Navigation:\n"
    "  run          the navigator loop on a board (the device service's job)\n"
    "  train        learn the rig model from a turn-in-place recording\n"
    "  ctl          send a request to a running `bodynav run` (its control socket)\n"
    "Tools:\n"
    "  check        validate a board file or tuning file\n"
    "  compare      similarity and horizontal shift (rotation with --rig) between two images\n"
    "  map info     what a saved map holds (nodes, edges, places, loop closures, sections)\n"
    "  map plot     draw a saved map's graph to a PNG\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace bodynav::app;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
    std::fputs(kHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? 1 : 0;
  }
  const std::string cmd = argv[1];
  if (cmd == "sim") {
    const std::string sub = argc > 2 ? argv[2] : "";
    if (sub == "walk") return cmdSimWalk(argc, argv, 3);
    if (sub == "render") return cmdSimRender(argc, argv, 3);
    if (sub == "run") return cmdSimRun(argc, argv, 3);
    if (sub == "batch") return cmdSimBatch(argc, argv, 3);
    if (sub == "compare") return cmdSimCompare(argc, argv, 3);
    std::fprintf(stderr,
                 "bodynav: sim needs walk, render, run, batch or compare (see bodynav --help)\n");
    return 1;
  }
  if (cmd == "check") return cmdCheck(argc, argv, 2);
  if (cmd == "train") return cmdTrain(argc, argv, 2);
  if (cmd == "run") return cmdRun(argc, argv, 2);
  if (cmd == "ctl") return cmdCtl(argc, argv, 2);
  if (cmd == "compare") return cmdCompare(argc, argv, 2);
  if (cmd == "map") return cmdMap(argc, argv, 2);
  std::fprintf(stderr, "bodynav: unknown command '%s' (see bodynav --help)\n", cmd.c_str());
  return 1;
}
