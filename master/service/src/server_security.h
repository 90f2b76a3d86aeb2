// The master's side of CURVE (private to the master): its sockets as CURVE servers, the ZAP
// handler (RFC 27) that lets in only the allowed public keys, and the log of refused peers.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/service/master.h"
#include "zmq.hpp"

namespace shepherd::service {

// The allowed peers: every NAME.pub file of a folder, public key (Z85) -> NAME.
// Errors of Load: the folder cannot be read, or a .pub file is not a public key file (named).
absl::StatusOr<std::map<std::string, std::string>> LoadAllowedKeys(const std::string& dir);

class ServerSecurity {
 public:
  struct Socket {
    zmq::socket_t* socket;
    std::string endpoint;  // as configured, for the log
  };

  // With keys.enabled(): loads the key pair and the allowed folder, starts the thread that
  // answers ZAP requests in `context` and watches the sockets' handshakes, and makes every
  // socket a CURVE server; call it before the sockets bind. Without: logs a warning for each
  // endpoint that is not loopback and returns an object that does nothing.
  // Errors: InvalidArgument naming curve.secret_key_file / curve.allowed_keys_dir, or
  // FailedPrecondition when libzmq has no CURVE.
  static absl::StatusOr<std::unique_ptr<ServerSecurity>> Start(zmq::context_t& context,
                                                               const CurveServerKeys& keys,
                                                               const std::vector<Socket>& sockets);
  // Stops the thread. Destroy it after the sockets are closed (so that no handshake can
  // happen without the ZAP handler).
  ~ServerSecurity();

 private:
  struct Monitor {
    zmq::socket_t pair;
    std::string endpoint;
    std::map<int, std::string> peer_by_fd;  // accepted connections (best effort: getpeername)
    std::string pending_failure;  // a handshake failed; its DISCONNECTED event names the fd
  };

  ServerSecurity() = default;
  void Serve();
  void AnswerZap(std::vector<zmq::message_t>& request);
  void OnMonitorEvent(Monitor& monitor, std::vector<zmq::message_t>& event);
  // Logs "refused MESSAGE" at warn level, at most once a minute per `group` (peer and reason)
  // so that a refused peer's reconnects (every 100 ms) do not flood the log.
  void LogRefused(const std::string& group, const std::string& message);

  std::string allowed_dir_;
  std::map<std::string, std::string> allowed_;  // public key -> name
  std::int64_t last_scan_ms_ = 0;
  std::unique_ptr<zmq::socket_t> zap_;
  std::vector<std::unique_ptr<Monitor>> monitors_;
  struct Refusal {
    std::int64_t last_logged_ms = 0;
    std::int64_t since = 0;  // refusals not logged since
  };
  std::map<std::string, Refusal> refusals_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace shepherd::service
