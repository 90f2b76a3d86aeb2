// Reading SQLite's write-ahead log file directly, to tell how much of it a crash tore off
// (the job store reports the frames SQLite dropped on recovery).
#pragma once

#include <cstdint>
#include <string>

namespace shepherd::service {

// The committed frames of the write-ahead log at `wal_path` as the file holds them (the WAL
// format of sqlite.org/fileformat.html): frames carrying the header's salts, up to the last
// commit frame among them. SQLite keeps only those before the first damaged frame; the
// difference is what a torn log lost. 0 if there is no usable log (missing, short, not a WAL).
std::int64_t CommittedWalFrames(const std::string& wal_path);

}  // namespace shepherd::service
