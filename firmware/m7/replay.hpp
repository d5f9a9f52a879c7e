// --replay DIR: a docking recorded by `mdock simulate --out DIR --record-frames`, replayed
// through the child robot on the board: each frame streamed row by row into the streaming
// detector, its detection and the recorded inputs into ChildRobot::Step, one line of what
// the child did per step (robot/child_replay.hpp's outputs.txt format) on stdout.
#pragma once

namespace mdock::firmware {

int RunReplay(const char* dir);

}  // namespace mdock::firmware
