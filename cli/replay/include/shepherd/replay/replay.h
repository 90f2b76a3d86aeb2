// The replay viewer: an episode trace as a self-contained HTML page (inline SVG, CSS and
// JavaScript; no network) that animates it, or as an SVG still of the final positions with
// the robots' trails.
//
// Page: the octagonal arena and its floor (white discs for herding), every robot as a disc of
// its LED colour (shepherds with a thick black ring, sheep with a thin one; a line shows the
// heading), trails, play/pause, a scrub slider, a speed menu and the mission's score over time
// with a cursor. The page's URL fragment "#step=N" opens it paused at step N (for screenshots).
#pragma once

#include <string>

#include "shepherd/replay/trace.h"

namespace shepherd::experiment {

std::string RenderReplayHtml(const EpisodeTrace& trace);
std::string RenderReplaySvg(const EpisodeTrace& trace);

// The fill colour the viewer uses for a LED (also what the screenshot test looks for).
const char* LedColor(sim::Led led);

}  // namespace shepherd::experiment
