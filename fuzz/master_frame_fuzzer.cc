// libFuzzer harness of the master's handling of one incoming message.
//
// Two layers per input:
//  1. wire.h's Decode (the pure check every peer applies to a frame): no crash; a rejection
//     carries an ErrorCode other than UNSPECIFIED; an accepted envelope has the current version
//     and a body, and re-encodes to a frame that decodes to the same bytes again.
//  2. A real Master (master.h) on a thread of this process, with a state directory in /tmp and
//     the production engine factory, receives the input as one message from a DEALER socket
//     over loopback TCP, then a GetMasterInfo probe; the master must answer the probe within
//     10 s (so it neither crashed, hung nor stopped serving) and its Run() must not return.
//     The first input byte chooses the message's shape: one frame, a REQ-style [empty][frame],
//     or two frames (which the master must refuse), so all of HandleFrame is reached.
// The DEALER keeps its identity for the whole run, so a fuzzed Hello makes it a worker and later
// inputs act on that worker's state (work requests, result batches, goodbye).
#include <errno.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "fuzz_check.h"
#include "shepherd/service/master.h"
#include "shepherd/wire/wire.h"
#include "spdlog/spdlog.h"
#include "zmq.hpp"

namespace ss = shepherd::service;
namespace sw = shepherd::wire;
namespace sp = shepherd::proto;

namespace {

struct Harness {
  std::unique_ptr<ss::Master> master;
  std::atomic<bool> stop{false};
  std::atomic<bool> returned{false};
  std::thread thread;
  zmq::context_t context;
  std::unique_ptr<zmq::socket_t> dealer;
  std::uint64_t next_probe = 1u << 30;
  std::string state_dir;
};

Harness* harness = nullptr;

// libFuzzer's timers (SIGALRM for -timeout) interrupt blocking calls: cppzmq throws EINTR.
// Returns false if `call` was interrupted (the caller retries), rethrows anything else.
template <typename Call>
bool Retry(Call&& call) {
  try {
    call();
    return true;
  } catch (const zmq::error_t& e) {
    if (e.num() != EINTR) throw;
    return false;
  }
}

void Send(zmq::const_buffer data, zmq::send_flags flags) {
  while (!Retry([&] { (void)harness->dealer->send(data, flags); })) {
  }
}

void CheckDecode(std::string_view frame) {
  sp::ErrorCode code = sp::ERROR_INVALID_ARGUMENT;
  auto e = sw::Decode(frame, &code);
  if (!e.ok()) {
    FUZZ_CHECK(code != sp::ERROR_UNSPECIFIED, "rejected without a code: %s",
               e.status().ToString().c_str());
    return;
  }
  FUZZ_CHECK(e->version() == sw::kProtocolVersion, "accepted version %u", e->version());
  FUZZ_CHECK(e->body_case() != sp::Envelope::BODY_NOT_SET, "accepted an envelope without body");
  const std::string encoded = sw::Encode(*e);
  auto again = sw::Decode(encoded, &code);
  FUZZ_CHECK(again.ok(), "re-encoded envelope rejected: %s", again.status().ToString().c_str());
  FUZZ_CHECK(sw::Encode(*again) == encoded, "re-encoding is not stable");
}

// Waits for the reply to probe `id`, dropping everything else the master sends (welcomes,
// evaluation batches, error replies).
void AwaitProbe(std::uint64_t id) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    FUZZ_CHECK(!harness->returned.load(), "the master's Run() returned");
    zmq::pollitem_t item{harness->dealer->handle(), 0, ZMQ_POLLIN, 0};
    if (!Retry([&] { zmq::poll(&item, 1, std::chrono::milliseconds(100)); })) continue;
    if (!(item.revents & ZMQ_POLLIN)) continue;
    std::vector<zmq::message_t> parts;
    while (true) {
      zmq::message_t part;
      while (!Retry([&] { (void)harness->dealer->recv(part, zmq::recv_flags::none); })) {
      }
      bool more = part.more();
      parts.push_back(std::move(part));
      if (!more) break;
    }
    sp::ErrorCode code;
    auto e = sw::Decode(parts.back().to_string_view(), &code);
    FUZZ_CHECK(e.ok(), "the master sent a frame it would refuse: %s",
               e.status().ToString().c_str());
    if (e->request_id() == id && e->has_master_info()) return;
  }
  FUZZ_CHECK(false, "the master did not answer probe %llu within 10 s",
             static_cast<unsigned long long>(id));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);  // the master logs every refused frame
  harness = new Harness;  // never freed: the master thread runs until the process exits
  ss::MasterOptions options;
  options.listen_endpoint = "tcp://127.0.0.1:*";
  options.status_endpoint = "tcp://127.0.0.1:*";
  // Every input comes from one client and no job ever finishes: with the open-job limits, the
  // submit path past the limit check would be closed after 16 jobs. The evaluations-per-job
  // limit stays (it keeps fuzzed huge populations from exhausting the harness).
  options.max_open_jobs = 0;
  options.max_open_jobs_per_client = 0;
  options.state_dir = (std::filesystem::temp_directory_path() /
                       ("shepherd-master-fuzz-" + std::to_string(getpid())))
                          .string();
  std::filesystem::remove_all(options.state_dir);
  harness->state_dir = options.state_dir;
  // libFuzzer ends a run with exit(): remove the fuzzed jobs' store then (not after a crash).
  std::atexit([] {
    std::error_code ignored;
    std::filesystem::remove_all(harness->state_dir, ignored);
  });
  auto master = ss::Master::Create(options);
  FUZZ_CHECK(master.ok(), "%s", master.status().ToString().c_str());
  harness->master = std::move(*master);
  harness->thread = std::thread([] {
    absl::Status st = harness->master->Run(harness->stop);
    std::fprintf(stderr, "master Run() returned: %s\n", st.ToString().c_str());
    harness->returned = true;
  });
  harness->thread.detach();
  harness->dealer = std::make_unique<zmq::socket_t>(harness->context, zmq::socket_type::dealer);
  harness->dealer->set(zmq::sockopt::linger, 0);
  harness->dealer->connect(harness->master->listen_endpoint());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int shape = data[0] % 3;
  std::string_view frame(reinterpret_cast<const char*>(data + 1), size - 1);
  CheckDecode(frame);
  switch (shape) {
    case 0:
      Send(zmq::buffer(frame), zmq::send_flags::none);
      break;
    case 1:
      Send(zmq::const_buffer(nullptr, 0), zmq::send_flags::sndmore);
      Send(zmq::buffer(frame), zmq::send_flags::none);
      break;
    default: {
      std::size_t half = frame.size() / 2;
      Send(zmq::buffer(frame.substr(0, half)), zmq::send_flags::sndmore);
      Send(zmq::buffer(frame.substr(half)), zmq::send_flags::none);
      break;
    }
  }
  sp::Envelope probe = sw::NewEnvelope(++harness->next_probe);
  probe.mutable_get_master_info();
  const std::string probe_frame = sw::Encode(probe);
  Send(zmq::buffer(probe_frame), zmq::send_flags::none);
  AwaitProbe(harness->next_probe);
  return 0;
}
