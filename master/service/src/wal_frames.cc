#include "src/wal_frames.h"

#include <cstring>
#include <fstream>

namespace shepherd::service {
namespace {

std::uint32_t BigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

}  // namespace

std::int64_t CommittedWalFrames(const std::string& wal_path) {
  std::ifstream in(wal_path, std::ios::binary);
  unsigned char header[32];
  if (!in.read(reinterpret_cast<char*>(header), sizeof(header))) return 0;
  const std::uint32_t magic = BigEndian32(header);
  const std::uint32_t page_size = BigEndian32(header + 8);
  if ((magic != 0x377f0682 && magic != 0x377f0683) || page_size < 512 || page_size > 65536 ||
      (page_size & (page_size - 1)) != 0) {
    return 0;
  }
  std::int64_t committed = 0;
  unsigned char frame[24];
  for (std::int64_t i = 0;; ++i) {
    in.seekg(32 + i * (24 + static_cast<std::int64_t>(page_size)));
    if (!in.read(reinterpret_cast<char*>(frame), sizeof(frame))) break;
    const bool ours = std::memcmp(frame + 8, header + 16, 8) == 0;
    if (ours && BigEndian32(frame + 4) != 0) committed = i + 1;
  }
  return committed;
}

}  // namespace shepherd::service
