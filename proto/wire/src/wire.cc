#include "shepherd/wire/wire.h"

#include "absl/strings/str_cat.h"

namespace shepherd::wire {

proto::Envelope NewEnvelope(std::uint64_t request_id) {
  proto::Envelope e;
  e.set_version(kProtocolVersion);
  e.set_request_id(request_id);
  return e;
}

std::string Encode(const proto::Envelope& envelope) { return envelope.SerializeAsString(); }

std::size_t EncodedSize(const proto::Envelope& envelope) { return envelope.ByteSizeLong(); }

void EncodeInto(const proto::Envelope& envelope, void* out) {
  envelope.SerializeWithCachedSizesToArray(static_cast<std::uint8_t*>(out));
}

absl::Status RestoreControllers(proto::EvaluationBatch& batch) {
  if (batch.evaluations_size() > 0 && batch.evaluations(0).same_controller()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "batch ", batch.batch_id(), ": its first evaluation has same_controller set"));
  }
  for (int i = 1; i < batch.evaluations_size(); ++i) {
    proto::Evaluation* ev = batch.mutable_evaluations(i);
    if (!ev->same_controller()) continue;
    ev->set_controller(batch.evaluations(i - 1).controller());
    ev->set_same_controller(false);
  }
  return absl::OkStatus();
}

absl::Status DecodeInto(std::string_view frame, proto::Envelope* out, proto::ErrorCode* code) {
  *code = proto::ERROR_UNSPECIFIED;
  if (frame.size() > kMaxMessageBytes) {
    *code = proto::ERROR_TOO_LARGE;
    return absl::InvalidArgumentError(absl::StrCat("message of ", frame.size(),
                                                   " bytes exceeds the cap of ",
                                                   kMaxMessageBytes));
  }
  if (frame.empty()) {
    *code = proto::ERROR_MALFORMED;
    return absl::InvalidArgumentError("empty frame");
  }
  proto::Envelope& e = *out;
  if (!e.ParseFromArray(frame.data(), static_cast<int>(frame.size()))) {
    *code = proto::ERROR_MALFORMED;
    return absl::InvalidArgumentError(
        absl::StrCat("frame of ", frame.size(), " bytes is not a protocol Envelope"));
  }
  if (e.version() != kProtocolVersion) {
    *code = proto::ERROR_VERSION;
    return absl::InvalidArgumentError(absl::StrCat("protocol version ", e.version(),
                                                   " is not supported (this peer speaks ",
                                                   kProtocolVersion, ")"));
  }
  if (e.body_case() == proto::Envelope::BODY_NOT_SET) {
    *code = proto::ERROR_MALFORMED;
    return absl::InvalidArgumentError("envelope without a message body");
  }
  return absl::OkStatus();
}

absl::StatusOr<proto::Envelope> Decode(std::string_view frame, proto::ErrorCode* code) {
  proto::Envelope e;
  if (absl::Status st = DecodeInto(frame, &e, code); !st.ok()) return st;
  return e;
}

Sender SenderToMaster(proto::Envelope::BodyCase body) {
  using E = proto::Envelope;
  switch (body) {
    case E::kHello:
    case E::kWorkRequest:
    case E::kResultBatch:
    case E::kHeartbeat:
      return Sender::kWorker;
    case E::kSubmitJob:
    case E::kListJobs:
    case E::kGetJobStatus:
    case E::kGetJobResult:
    case E::kGetJobEvaluations:
    case E::kCancelJob:
    case E::kListWorkers:
      return Sender::kClient;
    case E::kGoodbye:
    case E::kError:
    case E::kGetMasterInfo:
      return Sender::kAnyPeer;
    case E::kCancelEvaluations:  // master -> worker only
      return Sender::kNoPeer;
    default:  // Welcome, EvaluationBatch, ResultAck, the replies, BODY_NOT_SET
      return Sender::kNoPeer;
  }
}

proto::Envelope MakeError(proto::ErrorCode code, absl::string_view message,
                          std::uint64_t request_id) {
  proto::Envelope e = NewEnvelope(request_id);
  e.mutable_error()->set_code(code);
  e.mutable_error()->set_message(std::string(message));
  return e;
}

std::string ResolveAdvertised(std::string_view endpoint, std::string_view master_endpoint) {
  auto host_of = [](std::string_view ep, std::size_t* host_begin, std::size_t* host_end) {
    std::size_t scheme = ep.find("://");
    *host_begin = scheme == std::string_view::npos ? 0 : scheme + 3;
    std::size_t colon = ep.rfind(':');
    *host_end = (colon == std::string_view::npos || colon < *host_begin) ? ep.size() : colon;
  };
  std::size_t b = 0, e = 0, mb = 0, me = 0;
  host_of(endpoint, &b, &e);
  std::string_view host = endpoint.substr(b, e - b);
  if (host != "*" && host != "0.0.0.0" && host != "::" && host != "[::]") {
    return std::string(endpoint);
  }
  host_of(master_endpoint, &mb, &me);
  return std::string(endpoint.substr(0, b)) + std::string(master_endpoint.substr(mb, me - mb)) +
         std::string(endpoint.substr(e));
}

}  // namespace shepherd::wire
