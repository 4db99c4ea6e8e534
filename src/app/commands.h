// The bodynav subcommands. Each returns the process exit code and prints its own errors as one
// line.
#pragma once

namespace bodynav::app {

int cmdSimWalk(int argc, char** argv, int first);
int cmdSimRender(int argc, char** argv, int first);
int cmdCheck(int argc, char** argv, int first);
int cmdTrain(int argc, char** argv, int first);
int cmdSimRun(int argc, char** argv, int first);
int cmdSimBatch(int argc, char** argv, int first);
int cmdSimCompare(int argc, char** argv, int first);
int cmdRun(int argc, char** argv, int first);
int cmdCompare(int argc, char** argv, int first);
int cmdMap(int argc, char** argv, int first);
int cmdCtl(int argc, char** argv, int first);

}  // namespace bodynav::app
