// The dashboard's page: one static HTML document with its style and script; everything it
// shows arrives as server-sent events from /events (server.h), so it updates without
// reloading. Element ids the tests read: #state (connection), rows #job-ID with
// data-results (finished evaluations now) and data-first-results (at the first event).
#pragma once

#include <string_view>

namespace shepherd::dashboard {

std::string_view DashboardPage();

}  // namespace shepherd::dashboard
