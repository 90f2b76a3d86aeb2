// Framing of the protocol (proto/shepherd/protocol.proto) on ZeroMQ sockets: one Envelope per
// frame, versioned, size-capped. Shared by the master, the worker and the client so that every
// peer applies the same rules.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "shepherd/protocol.pb.h"

namespace shepherd::wire {

inline constexpr std::uint32_t kProtocolVersion = 1;
// Messages over this size are refused with ERROR_TOO_LARGE (the payload is dropped unread).
inline constexpr std::size_t kMaxMessageBytes = 16u << 20;
// ZeroMQ's own cap (ZMQ_MAXMSGSIZE) on workers' and clients' sockets: a peer sending more is
// disconnected by libzmq. The master's socket has a lower one (kMaxMessageBytes + 1 MiB), so
// that what a connection can make it buffer stays small (docs/service.md "Limits").
inline constexpr std::int64_t kHardMaxMessageBytes = 64ll << 20;

// An envelope with the current version and `request_id`.
proto::Envelope NewEnvelope(std::uint64_t request_id = 0);

std::string Encode(const proto::Envelope& envelope);
// Encode without the string: EncodedSize first (it also caches the sizes the encoding uses,
// so `envelope` must not change in between), then EncodeInto a buffer of exactly that many
// bytes (a ZeroMQ message, sent without another copy).
std::size_t EncodedSize(const proto::Envelope& envelope);
void EncodeInto(const proto::Envelope& envelope, void* out);

// Parses and checks one frame. Errors (with the ErrorCode to send back in `*code`):
// too large, not an Envelope, wrong version, no body.
absl::StatusOr<proto::Envelope> Decode(std::string_view frame, proto::ErrorCode* code);
// Decode into `*out` (which may live on a protobuf arena; it is overwritten). The same checks
// and errors; on an error `*out` holds whatever was parsed and must not be used.
absl::Status DecodeInto(std::string_view frame, proto::Envelope* out, proto::ErrorCode* code);

// A worker's side of Evaluation.same_controller: fills each left-out controller in with the
// previous evaluation's, in place. Error (the batch is left as it is): a batch's first
// evaluation has same_controller set.
absl::Status RestoreControllers(proto::EvaluationBatch& batch);

// Who may send a message to the master: the protocol's one table of senders (wire.cc). The
// master refuses a worker message from a client key and a client message from a worker key
// (docs/security.md); it accepts no message of kNoPeer (replies and what only it sends).
enum class Sender { kWorker, kClient, kAnyPeer, kNoPeer };
Sender SenderToMaster(proto::Envelope::BodyCase body);

proto::Envelope MakeError(proto::ErrorCode code, absl::string_view message,
                          std::uint64_t request_id = 0);

// "tcp://0.0.0.0:5556" seen from a client that reached the master at "tcp://10.0.0.2:5555"
// becomes "tcp://10.0.0.2:5556" (wildcard hosts replaced by the master's host).
std::string ResolveAdvertised(std::string_view endpoint, std::string_view master_endpoint);

}  // namespace shepherd::wire
