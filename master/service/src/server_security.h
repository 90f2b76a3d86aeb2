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
#include "shepherd/common/clock.h"
#include "shepherd/service/master_options.h"
#include "zmq.hpp"

namespace shepherd::service {

// What an allowed key may do, from where its NAME.pub lies in the allowed folder: at the top,
// anything (worker and client); in workers/, only run as a worker; in clients/, only act as a
// client (submit, read, cancel, watch).
enum class PeerRole { kAny, kWorker, kClient };

// The role's name as the ZAP handler hands it on ("any", "worker", "client").
const char* PeerRoleName(PeerRole role);

// The message property (ZAP metadata) that carries a CURVE peer's role; absent without CURVE.
inline constexpr const char* kRoleProperty = "X-Shepherd-Role";

struct AllowedKey {
  std::string name;  // the .pub file's stem: the ZAP User-Id
  PeerRole role = PeerRole::kAny;
};

// The allowed peers, public key (Z85) -> key: every NAME.pub file of `dir` and of its
// subfolders workers/ and clients/ (either may be missing).
// Errors: a folder cannot be read, a .pub file is not a public key file, or one key is in two
// files (each named).
absl::StatusOr<std::map<std::string, AllowedKey>> LoadAllowedKeys(const std::string& dir);

class ServerSecurity {
 public:
  struct Socket {
    zmq::socket_t* socket;
    std::string endpoint;  // as configured, for the log
    bool status = false;   // the status PUB socket: worker keys are refused there
  };

  // With keys.enabled(): loads the key pair and the allowed folder, starts the thread that
  // answers ZAP requests in `context` and watches the sockets' handshakes, and makes every
  // socket a CURVE server; call it before the sockets bind. Without: logs a warning for each
  // endpoint that is not loopback and returns an object that does nothing.
  // Errors: InvalidArgument naming curve.secret_key_file / curve.allowed_keys_dir, or
  // FailedPrecondition when libzmq has no CURVE. `clock` (it must outlive the object) times
  // the rescans of the allowed folder and the rate of refusal log lines.
  static absl::StatusOr<std::unique_ptr<ServerSecurity>> Start(zmq::context_t& context,
                                                               const CurveServerKeys& keys,
                                                               const std::vector<Socket>& sockets,
                                                               const Clock& clock = SystemClock());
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

  explicit ServerSecurity(const Clock& clock) : clock_(clock) {}
  void Serve();
  void AnswerZap(std::vector<zmq::message_t>& request);
  void OnMonitorEvent(Monitor& monitor, std::vector<zmq::message_t>& event);
  // Logs "refused MESSAGE" at warn level, at most once a minute per `group` (peer and reason)
  // so that a refused peer's reconnects (every 100 ms) do not flood the log.
  void LogRefused(const std::string& group, const std::string& message);

  const Clock& clock_;
  std::string allowed_dir_;
  std::map<std::string, AllowedKey> allowed_;  // public key -> name and role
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
