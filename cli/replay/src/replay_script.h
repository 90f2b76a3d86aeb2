// The replay page's style sheet and script: play, scrub, speed, trails; zoom (wheel) and pan
// (drag) of the arena, robot ids, and a click on a robot shows what it sensed at the step shown,
// its LED and its FSM state. The script reads the trace JSON of replay.cc (#trace) and the
// elements RenderReplayHtml writes (#arena-view, #robots, #trails, #ids, #inspect, ...).
#pragma once

namespace shepherd::experiment {

extern const char* const kReplayStyle;
extern const char* const kReplayScript;

}  // namespace shepherd::experiment
