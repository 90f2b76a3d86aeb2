// ZeroMQ CURVE (RFC 26) for the service: key pairs, the key files of `shepherd keygen`, and
// making a socket a CURVE client of the master. Transport-level only: the protocol is the same
// with or without CURVE. The master's side (CURVE server, ZAP handler) is in master.h.
//
// Key files are text, one `name = value` a line, `#` starts a comment line:
//   NAME.key (the key pair, secret: mode 0600)   NAME.pub (the public key, to hand out)
//     public-key = <40 Z85 characters>             public-key = <40 Z85 characters>
//     secret-key = <40 Z85 characters>
// Thread safety: every function is thread-safe (no shared state).
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace shepherd {

inline constexpr std::size_t kCurveKeyChars = 40;  // a 32-byte key in Z85

struct CurveKeyPair {
  std::string public_key;  // Z85
  std::string secret_key;  // Z85; empty when only the public key is known
};

// OK when libzmq was built with CURVE (zmq_has("curve")); FailedPrecondition saying so if not.
absl::Status CheckCurveAvailable();

// A fresh key pair (zmq_curve_keypair). Error: no CURVE in libzmq.
absl::StatusOr<CurveKeyPair> GenerateCurveKeyPair();

// The text of a key file: the key pair (with_secret) or the public key only.
std::string FormatCurveKeyFile(const CurveKeyPair& keys, bool with_secret);

// Parses key-file text. With need_secret, the secret key is required and must belong to the
// public key. Errors (InvalidArgument) name `source_name` and the line.
absl::StatusOr<CurveKeyPair> ParseCurveKeyFile(std::string_view text, std::string_view source_name,
                                               bool need_secret);

// Reads a NAME.key file (public and secret key). Errors: unreadable (named) or as above.
absl::StatusOr<CurveKeyPair> LoadCurveKeyPair(const std::string& path);
// Reads the public key of a NAME.pub (or NAME.key) file.
absl::StatusOr<std::string> LoadCurvePublicKey(const std::string& path);

// Writes DIR/NAME.key (mode 0600) and DIR/NAME.pub, creating DIR. Errors: a file exists and
// not `overwrite` (AlreadyExists), NAME is not [A-Za-z0-9._-]+ (InvalidArgument), unwritable.
absl::Status WriteCurveKeyFiles(const std::string& dir, const std::string& name,
                                const CurveKeyPair& keys, bool overwrite);

// What a worker or client needs to reach a master that uses CURVE.
struct CurveClientKeys {
  std::string server_public_key;  // the master's; empty: plain (no CURVE)
  CurveKeyPair own;               // this peer's key pair
  bool enabled() const { return !server_public_key.empty(); }
};

// Loads the master's public key and the peer's key pair; both paths empty: plain (CURVE off).
// Errors: only one of the two given, no CURVE in libzmq, or a file as LoadCurve*.
absl::StatusOr<CurveClientKeys> LoadCurveClientKeys(const std::string& master_public_key_file,
                                                    const std::string& key_pair_file);

// Makes `zmq_socket` (a libzmq socket handle, before connect) a CURVE client of the master;
// nothing when !keys.enabled(). Error: libzmq refused an option (named).
absl::Status ApplyCurveClient(void* zmq_socket, const CurveClientKeys& keys);

// Watches the handshakes of a worker's or client's socket (a libzmq monitor), so that a master
// that does not answer can be explained ("the master refused this peer's CURVE key").
// Not thread-safe: use it on the thread of the socket; destroy it before the context.
class HandshakeWatch {
 public:
  // Starts watching `zmq_socket` (call before connect) through a socket in `zmq_context`;
  // `curve`: whether this side uses CURVE (for the wording).
  HandshakeWatch(void* zmq_context, void* zmq_socket, bool curve);
  ~HandshakeWatch();
  HandshakeWatch(const HandshakeWatch&) = delete;
  HandshakeWatch& operator=(const HandshakeWatch&) = delete;
  // The last handshake failure in words, or empty (none, or a handshake succeeded since).
  std::string LastFailure();

 private:
  void* pair_ = nullptr;
  bool curve_;
  std::string last_;
};

// True for endpoints reachable from this machine only: tcp:// on 127.0.0.0/8, ::1 or
// localhost, ipc:// and inproc://. Anything else (a wildcard, an interface, a host name) false.
bool IsLoopbackEndpoint(std::string_view endpoint);

}  // namespace shepherd
