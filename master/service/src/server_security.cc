#include "src/server_security.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "shepherd/curve/curve.h"
#include "spdlog/spdlog.h"
#include "src/fmt_absl.h"
#include "zmq_addon.hpp"

namespace shepherd::service {
namespace {

constexpr const char* kZapEndpoint = "inproc://zeromq.zap.01";  // fixed by RFC 27
constexpr const char* kZapDomain = "shepherd";
constexpr const char* kStatusZapDomain = "shepherd-status";  // the status PUB socket
constexpr std::int64_t kRescanIntervalMs = 1000;
constexpr std::int64_t kRefusalLogIntervalMs = 60000;

// The peer's IP address of a connected socket ("203.0.113.7"); empty when it cannot be told.
std::string PeerOf(int fd) {
  sockaddr_storage addr{};
  socklen_t len = sizeof(addr);
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return "";
  char host[INET6_ADDRSTRLEN] = {0};
  if (addr.ss_family == AF_INET) {
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(&addr)->sin_addr, host, sizeof(host));
  } else if (addr.ss_family == AF_INET6) {
    inet_ntop(AF_INET6, &reinterpret_cast<sockaddr_in6*>(&addr)->sin6_addr, host, sizeof(host));
  } else {
    return "a local (ipc) peer";
  }
  return host;
}

std::string HandshakeFailure(std::uint32_t code) {
  switch (code) {
    case ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH:
      return "it does not speak CURVE (a worker or client without --curve-key?)";
    case ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC:
      return "CURVE decryption failed (it has a wrong --curve-master-key?)";
    default:
      return absl::StrCat("bad handshake (ZMTP error 0x", absl::Hex(code), ")");
  }
}

// The .pub files directly in `dir`, sorted; a missing folder has none when `optional`.
absl::Status ListPublicKeyFiles(const std::filesystem::path& dir, bool optional,
                                std::vector<std::filesystem::path>* files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (optional && !fs::exists(dir, ec)) return absl::OkStatus();
  std::vector<fs::path> found;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".pub") found.push_back(it->path());
  }
  if (ec) {
    return absl::InvalidArgumentError(absl::StrCat("curve.allowed_keys_dir: cannot read ",
                                                   dir.string(), ": ", ec.message()));
  }
  std::sort(found.begin(), found.end());
  files->insert(files->end(), found.begin(), found.end());
  return absl::OkStatus();
}

absl::StatusOr<std::map<std::string, AllowedKey>> ScanAllowedKeys(
    const std::string& dir, std::vector<std::string>* problems) {
  namespace fs = std::filesystem;
  struct Group {
    const char* subfolder;
    PeerRole role;
  };
  const Group groups[] = {{"", PeerRole::kAny}, {"workers", PeerRole::kWorker},
                          {"clients", PeerRole::kClient}};
  std::map<std::string, AllowedKey> allowed;
  std::map<std::string, std::string> file_of;
  for (const Group& group : groups) {
    std::vector<fs::path> files;
    const bool top = group.subfolder[0] == '\0';
    const fs::path folder = top ? fs::path(dir) : fs::path(dir) / group.subfolder;
    if (absl::Status st = ListPublicKeyFiles(folder, !top, &files); !st.ok()) return st;
    for (const fs::path& file : files) {
      auto key = LoadCurvePublicKey(file.string());
      std::string problem;
      if (!key.ok()) {
        problem = std::string(key.status().message());
      } else if (auto seen = file_of.find(*key); seen != file_of.end()) {
        problem = absl::StrCat(file.string(), " holds the same key as ", seen->second);
      } else {
        allowed.emplace(*key, AllowedKey{file.stem().string(), group.role});
        file_of.emplace(*key, file.string());
        continue;
      }
      if (problems == nullptr) {
        return absl::InvalidArgumentError(absl::StrCat("curve.allowed_keys_dir: ", problem));
      }
      problems->push_back(problem);
    }
  }
  return allowed;
}

// ZMTP metadata (RFC 23) of one property, as a ZAP reply's last frame carries it.
std::string Metadata(std::string_view name, std::string_view value) {
  std::string out;
  out.push_back(static_cast<char>(name.size()));
  out.append(name);
  const auto n = static_cast<std::uint32_t>(value.size());
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((n >> shift) & 0xff));
  out.append(value);
  return out;
}

}  // namespace

const char* PeerRoleName(PeerRole role) {
  switch (role) {
    case PeerRole::kWorker: return "worker";
    case PeerRole::kClient: return "client";
    case PeerRole::kAny: break;
  }
  return "any";
}

absl::StatusOr<std::map<std::string, AllowedKey>> LoadAllowedKeys(const std::string& dir) {
  return ScanAllowedKeys(dir, nullptr);
}

absl::StatusOr<std::unique_ptr<ServerSecurity>> ServerSecurity::Start(
    zmq::context_t& context, const CurveServerKeys& keys, const std::vector<Socket>& sockets,
    const Clock& clock) {
  std::unique_ptr<ServerSecurity> security(new ServerSecurity(clock));
  if (!keys.enabled()) {
    for (const Socket& s : sockets) {
      if (!IsLoopbackEndpoint(s.endpoint)) {
        spdlog::warn(
            "master: {} is reachable from other machines and CURVE is off: anyone who can "
            "connect can submit, cancel and read jobs (give --curve-secret-key and "
            "--curve-allowed-dir; see docs/security.md)",
            s.endpoint);
      }
    }
    return security;
  }
  if (keys.secret_key_file.empty()) {
    return absl::InvalidArgumentError(
        "curve.secret_key_file: missing (--curve-allowed-dir needs --curve-secret-key)");
  }
  if (keys.allowed_keys_dir.empty()) {
    return absl::InvalidArgumentError(
        "curve.allowed_keys_dir: missing (--curve-secret-key needs --curve-allowed-dir)");
  }
  if (absl::Status st = CheckCurveAvailable(); !st.ok()) return st;
  auto own = LoadCurveKeyPair(keys.secret_key_file);
  if (!own.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("curve.secret_key_file: ", own.status().message()));
  }
  struct stat info {};
  if (stat(keys.secret_key_file.c_str(), &info) == 0 && (info.st_mode & 0077) != 0) {
    spdlog::warn("master: {} (the master's secret key) is readable by other users (mode {:o}); "
                 "chmod 600 it",
                 keys.secret_key_file, info.st_mode & 0777);
  }
  auto allowed = LoadAllowedKeys(keys.allowed_keys_dir);
  if (!allowed.ok()) return allowed.status();
  security->allowed_dir_ = keys.allowed_keys_dir;
  security->allowed_ = std::move(*allowed);
  security->last_scan_ms_ = clock.NowMillis();
  if (security->allowed_.empty()) {
    spdlog::warn("master: no *.pub file in {}: every worker and client will be refused",
                 keys.allowed_keys_dir);
  }
  try {
    // The handler must be bound before any CURVE socket binds: libzmq lets a peer in without
    // asking when no handler is there.
    security->zap_ = std::make_unique<zmq::socket_t>(context, zmq::socket_type::rep);
    security->zap_->set(zmq::sockopt::linger, 0);
    security->zap_->bind(kZapEndpoint);
    int n = 0;
    for (const Socket& s : sockets) {
      s.socket->set(zmq::sockopt::curve_server, true);
      s.socket->set(zmq::sockopt::curve_secretkey, own->secret_key);
      s.socket->set(zmq::sockopt::zap_domain, s.status ? kStatusZapDomain : kZapDomain);
      auto monitor = std::make_unique<Monitor>();
      const std::string monitor_endpoint =
          absl::StrCat("inproc://shepherd.security.monitor.", n++);
      if (zmq_socket_monitor(s.socket->handle(), monitor_endpoint.c_str(),
                             ZMQ_EVENT_ACCEPTED | ZMQ_EVENT_DISCONNECTED |
                                 ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL |
                                 ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL) != 0) {
        throw zmq::error_t();
      }
      monitor->pair = zmq::socket_t(context, zmq::socket_type::pair);
      monitor->pair.set(zmq::sockopt::linger, 0);
      monitor->pair.connect(monitor_endpoint);
      monitor->endpoint = s.endpoint;
      security->monitors_.push_back(std::move(monitor));
    }
  } catch (const zmq::error_t& e) {
    return absl::InternalError(absl::StrCat("cannot set up CURVE: ", e.what()));
  }
  spdlog::info("master: CURVE on; {} allowed key(s) in {} (re-read when a peer connects, at "
               "most once a second)",
               security->allowed_.size(), security->allowed_dir_);
  // The sockets move to the thread here (thread creation is a full memory barrier).
  security->thread_ = std::thread([s = security.get()] { s->Serve(); });
  return security;
}

ServerSecurity::~ServerSecurity() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void ServerSecurity::Serve() {
  std::vector<zmq::pollitem_t> items;
  items.push_back({zap_->handle(), 0, ZMQ_POLLIN, 0});
  for (auto& m : monitors_) items.push_back({m->pair.handle(), 0, ZMQ_POLLIN, 0});
  std::vector<zmq::message_t> parts;
  while (!stop_.load()) {
    try {
      zmq::poll(items.data(), items.size(), std::chrono::milliseconds(50));
      if (items[0].revents & ZMQ_POLLIN) {
        parts.clear();
        if (zmq::recv_multipart(*zap_, std::back_inserter(parts), zmq::recv_flags::dontwait)) {
          AnswerZap(parts);
        }
      }
      for (std::size_t i = 0; i < monitors_.size(); ++i) {
        if (!(items[i + 1].revents & ZMQ_POLLIN)) continue;
        parts.clear();
        while (zmq::recv_multipart(monitors_[i]->pair, std::back_inserter(parts),
                                   zmq::recv_flags::dontwait)) {
          OnMonitorEvent(*monitors_[i], parts);
          parts.clear();
        }
      }
    } catch (const zmq::error_t& e) {
      if (e.num() == ETERM) return;
      if (e.num() != EINTR) spdlog::error("master: ZAP handler: {}", e.what());
    }
  }
}

void ServerSecurity::AnswerZap(std::vector<zmq::message_t>& request) {
  // Request (RFC 27): version, request id, domain, address, routing id, mechanism, credentials.
  // Reply: version, request id, status code, status text, user id, metadata.
  std::string request_id = request.size() > 1 ? request[1].to_string() : "";
  auto reply = [&](const char* code, const std::string& text, const std::string& user,
                   const std::string& metadata = "") {
    std::vector<zmq::message_t> out;
    out.emplace_back(std::string_view("1.0"));
    out.emplace_back(std::string_view(request_id));
    out.emplace_back(std::string_view(code));
    out.emplace_back(std::string_view(text));
    out.emplace_back(std::string_view(user));
    out.emplace_back(std::string_view(metadata));
    zmq::send_multipart(*zap_, out);
  };
  if (request.size() < 6 || request[0].to_string_view() != "1.0") {
    spdlog::warn("master: malformed ZAP request of {} frames refused", request.size());
    reply("400", "malformed ZAP request", "");
    return;
  }
  const std::string address = request[3].to_string();
  const std::string mechanism = request[5].to_string();
  if (mechanism != "CURVE" || request.size() != 7 || request[6].size() != 32) {
    LogRefused(absl::StrCat(address, "|", mechanism),
               absl::StrCat(address, ": mechanism ", mechanism, " (CURVE only)"));
    reply("400", "CURVE only", "");
    return;
  }
  char key[41];
  zmq_z85_encode(key, static_cast<const std::uint8_t*>(request[6].data()), 32);
  const std::int64_t now = clock_.NowMillis();
  if (now - last_scan_ms_ >= kRescanIntervalMs) {
    // Keys added to or removed from the folder count from the next connection on.
    last_scan_ms_ = now;
    std::vector<std::string> problems;
    auto allowed = ScanAllowedKeys(allowed_dir_, &problems);
    for (const std::string& p : problems) spdlog::warn("master: allowed key ignored: {}", p);
    if (allowed.ok()) {
      if (allowed->size() != allowed_.size()) {
        spdlog::info("master: {} allowed key(s) in {} now", allowed->size(), allowed_dir_);
      }
      allowed_ = std::move(*allowed);
    } else {
      spdlog::warn("master: keeping the allowed keys read before: {}", allowed.status().message());
    }
  }
  auto found = allowed_.find(key);
  if (found == allowed_.end()) {
    LogRefused(absl::StrCat(address, "|", key),
               absl::StrCat(address, ": its CURVE public key ", key, " is not in ", allowed_dir_));
    reply("400", "public key not allowed", "");
    return;
  }
  const AllowedKey& peer = found->second;
  if (peer.role == PeerRole::kWorker && request[2].to_string_view() == kStatusZapDomain) {
    LogRefused(absl::StrCat(address, "|", key, "|status"),
               absl::StrCat(address, ": '", peer.name,
                            "' is a worker key (workers/) and may not read the status socket"));
    reply("400", "worker keys may not subscribe to status", "");
    return;
  }
  spdlog::debug("master: CURVE peer '{}' ({}) connected from {}", peer.name,
                PeerRoleName(peer.role), address);
  reply("200", "OK", peer.name, Metadata(kRoleProperty, PeerRoleName(peer.role)));
}

void ServerSecurity::OnMonitorEvent(Monitor& m, std::vector<zmq::message_t>& event) {
  if (event.size() != 2 || event[0].size() != 6) return;
  std::uint16_t id;
  std::uint32_t value;
  std::memcpy(&id, event[0].data(), sizeof(id));
  std::memcpy(&value, static_cast<const char*>(event[0].data()) + 2, sizeof(value));
  switch (id) {
    case ZMQ_EVENT_ACCEPTED:
      m.peer_by_fd[static_cast<int>(value)] = PeerOf(static_cast<int>(value));
      break;
    case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL:
      m.pending_failure = HandshakeFailure(value);
      break;
    case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL:
      // What a peer without CURVE often causes (it sees the mismatch first and hangs up), but
      // also a peer that just left mid-handshake.
      m.pending_failure =
          "it hung up during the handshake (it does not speak CURVE: a worker or client "
          "without --curve-key? or it just left)";
      break;
    case ZMQ_EVENT_DISCONNECTED: {
      // With one I/O thread the failing connection's DISCONNECTED follows its failure event.
      auto peer = m.peer_by_fd.find(static_cast<int>(value));
      std::string who = peer != m.peer_by_fd.end() && !peer->second.empty()
                            ? peer->second
                            : std::string("a peer (gone before its address was read)");
      if (peer != m.peer_by_fd.end()) m.peer_by_fd.erase(peer);
      if (!m.pending_failure.empty()) {
        // The event names the bound endpoint (the port resolved); the configured one if not.
        const std::string local = event[1].size() > 0 ? event[1].to_string() : m.endpoint;
        LogRefused(absl::StrCat(who, "|", local, "|", m.pending_failure),
                   absl::StrCat(who, " on ", local, ": ", m.pending_failure));
        m.pending_failure.clear();
      }
      break;
    }
    default:
      break;
  }
  if (m.peer_by_fd.size() > 100000) m.peer_by_fd.clear();  // bounded, whatever happens
}

void ServerSecurity::LogRefused(const std::string& group, const std::string& message) {
  const std::int64_t now = clock_.NowMillis();
  if (refusals_.size() > 10000) refusals_.clear();  // bounded, whatever connects
  Refusal& r = refusals_[group];
  if (r.last_logged_ms != 0 && now - r.last_logged_ms < kRefusalLogIntervalMs) {
    ++r.since;
    return;
  }
  if (r.since > 0) {
    spdlog::warn("master: refused {} (and {} times more in the last minute)", message, r.since);
  } else {
    spdlog::warn("master: refused {}", message);
  }
  r.last_logged_ms = now;
  r.since = 0;
}

}  // namespace shepherd::service
