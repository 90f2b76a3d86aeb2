#include "shepherd/curve/curve.h"

#include <sys/stat.h>
#include <zmq.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace shepherd {
namespace {

bool IsZ85Key(std::string_view key) {
  if (key.size() != kCurveKeyChars) return false;
  std::string text(key);
  unsigned char bytes[32];
  return zmq_z85_decode(bytes, text.c_str()) != nullptr;
}

absl::StatusOr<std::string> ReadFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(
        absl::StrCat("cannot read ", what, " ", path, ": ", std::strerror(errno)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

absl::Status SetOption(void* socket, int option, const std::string& z85, const char* name) {
  // Z85 keys are given as 40 characters plus the terminating zero (41 bytes).
  if (zmq_setsockopt(socket, option, z85.c_str(), z85.size() + 1) != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot set ", name, ": ", zmq_strerror(zmq_errno())));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckCurveAvailable() {
  if (!zmq_has("curve")) {
    return absl::FailedPreconditionError(
        "this libzmq was built without CURVE (zmq_has(\"curve\") is false): install a libzmq "
        "with libsodium, e.g. Debian's libzmq5");
  }
  return absl::OkStatus();
}

absl::StatusOr<CurveKeyPair> GenerateCurveKeyPair() {
  if (absl::Status st = CheckCurveAvailable(); !st.ok()) return st;
  char public_key[41];
  char secret_key[41];
  if (zmq_curve_keypair(public_key, secret_key) != 0) {
    return absl::InternalError(
        absl::StrCat("zmq_curve_keypair failed: ", zmq_strerror(zmq_errno())));
  }
  CurveKeyPair keys{public_key, secret_key};
  std::memset(secret_key, 0, sizeof(secret_key));
  return keys;
}

std::string FormatCurveKeyFile(const CurveKeyPair& keys, bool with_secret) {
  if (with_secret) {
    return absl::StrCat(
        "# Shepherd CURVE key pair (shepherd keygen). SECRET: keep it private (mode 0600);\n"
        "# hand out only the .pub file next to it.\n"
        "public-key = ", keys.public_key, "\n",
        "secret-key = ", keys.secret_key, "\n");
  }
  return absl::StrCat(
      "# Shepherd CURVE public key (shepherd keygen): give it to the peers that must know this\n"
      "# one (the master's allowed folder, or the workers' and clients' --curve-master-key).\n"
      "public-key = ", keys.public_key, "\n");
}

absl::StatusOr<CurveKeyPair> ParseCurveKeyFile(std::string_view text,
                                               std::string_view source_name, bool need_secret) {
  const std::string source(source_name);  // Debian's abseil has its own string_view type
  CurveKeyPair keys;
  int line_number = 0;
  for (absl::string_view raw : absl::StrSplit(absl::string_view(text.data(), text.size()), '\n')) {
    ++line_number;
    absl::string_view line = absl::StripAsciiWhitespace(raw);
    if (line.empty() || line.front() == '#') continue;
    // At the first '=' only: '=' is a Z85 character too.
    std::pair<absl::string_view, absl::string_view> field =
        absl::StrSplit(line, absl::MaxSplits('=', 1));
    absl::string_view name = absl::StripAsciiWhitespace(field.first);
    absl::string_view value = absl::StripAsciiWhitespace(field.second);
    std::string* slot = nullptr;
    if (name == "public-key") {
      slot = &keys.public_key;
    } else if (name == "secret-key") {
      slot = &keys.secret_key;
    } else {
      return absl::InvalidArgumentError(absl::StrCat(
          source, ":", line_number, ": expected 'public-key = KEY' or 'secret-key = KEY'"));
    }
    if (!slot->empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(source, ":", line_number, ": ", name, " given twice"));
    }
    if (!IsZ85Key(std::string_view(value.data(), value.size()))) {
      return absl::InvalidArgumentError(absl::StrCat(source, ":", line_number, ": ", name,
                                                     " is not a ", kCurveKeyChars,
                                                     "-character Z85 key"));
    }
    *slot = std::string(value);
  }
  if (keys.public_key.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ": no public-key line (not a key file?)"));
  }
  if (need_secret) {
    if (keys.secret_key.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          source, ": no secret-key line (a .pub file? give the NAME.key file of the key pair)"));
    }
    char derived[41];
    if (zmq_curve_public(derived, keys.secret_key.c_str()) != 0 ||
        keys.public_key != derived) {
      return absl::InvalidArgumentError(
          absl::StrCat(source, ": public-key does not belong to secret-key"));
    }
  }
  return keys;
}

absl::StatusOr<CurveKeyPair> LoadCurveKeyPair(const std::string& path) {
  auto text = ReadFile(path, "key pair file");
  if (!text.ok()) return text.status();
  return ParseCurveKeyFile(*text, path, /*need_secret=*/true);
}

absl::StatusOr<std::string> LoadCurvePublicKey(const std::string& path) {
  auto text = ReadFile(path, "public key file");
  if (!text.ok()) return text.status();
  auto keys = ParseCurveKeyFile(*text, path, /*need_secret=*/false);
  if (!keys.ok()) return keys.status();
  return keys->public_key;
}

absl::Status WriteCurveKeyFiles(const std::string& dir, const std::string& name,
                                const CurveKeyPair& keys, bool overwrite) {
  const bool name_ok = !name.empty() && name != "." && name != ".." &&
                       name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                              "0123456789._-") == std::string::npos;
  if (!name_ok) {
    return absl::InvalidArgumentError(
        absl::StrCat("name: '", name, "' must be letters, digits, '.', '_' or '-'"));
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return absl::UnavailableError(absl::StrCat("cannot create ", dir, ": ", ec.message()));
  const fs::path secret = fs::path(dir) / (name + ".key");
  const fs::path pub = fs::path(dir) / (name + ".pub");
  if (!overwrite) {
    for (const fs::path& p : {secret, pub}) {
      if (fs::exists(p, ec)) {
        return absl::AlreadyExistsError(
            absl::StrCat(p.string(), " exists (give --force to replace the key pair)"));
      }
    }
  }
  // The secret file is created 0600 before anything is written into it.
  const std::string tmp = secret.string() + ".tmp";
  {
    mode_t old_mask = umask(077);
    std::ofstream out(tmp, std::ios::trunc);
    umask(old_mask);
    out << FormatCurveKeyFile(keys, /*with_secret=*/true);
    out.close();
    if (!out || chmod(tmp.c_str(), 0600) != 0) {
      fs::remove(tmp, ec);
      return absl::UnavailableError(absl::StrCat("cannot write ", secret.string()));
    }
  }
  fs::rename(tmp, secret, ec);
  if (ec) {
    return absl::UnavailableError(
        absl::StrCat("cannot write ", secret.string(), ": ", ec.message()));
  }
  std::ofstream out(pub, std::ios::trunc);
  out << FormatCurveKeyFile(keys, /*with_secret=*/false);
  out.close();
  if (!out) return absl::UnavailableError(absl::StrCat("cannot write ", pub.string()));
  return absl::OkStatus();
}

absl::StatusOr<CurveClientKeys> LoadCurveClientKeys(const std::string& master_public_key_file,
                                                    const std::string& key_pair_file) {
  CurveClientKeys keys;
  if (master_public_key_file.empty() && key_pair_file.empty()) return keys;
  if (master_public_key_file.empty()) {
    return absl::InvalidArgumentError(
        "curve: an own key pair (--curve-key) needs the master's public key too "
        "(--curve-master-key)");
  }
  if (key_pair_file.empty()) {
    return absl::InvalidArgumentError(
        "curve: the master's public key (--curve-master-key) needs an own key pair too "
        "(--curve-key; make one with shepherd keygen)");
  }
  if (absl::Status st = CheckCurveAvailable(); !st.ok()) return st;
  auto server = LoadCurvePublicKey(master_public_key_file);
  if (!server.ok()) return server.status();
  auto own = LoadCurveKeyPair(key_pair_file);
  if (!own.ok()) return own.status();
  keys.server_public_key = *server;
  keys.own = *own;
  return keys;
}

absl::Status ApplyCurveClient(void* socket, const CurveClientKeys& keys) {
  if (!keys.enabled()) return absl::OkStatus();
  if (absl::Status st = SetOption(socket, ZMQ_CURVE_SERVERKEY, keys.server_public_key,
                                  "the master's public key");
      !st.ok()) {
    return st;
  }
  if (absl::Status st = SetOption(socket, ZMQ_CURVE_PUBLICKEY, keys.own.public_key,
                                  "the public key");
      !st.ok()) {
    return st;
  }
  return SetOption(socket, ZMQ_CURVE_SECRETKEY, keys.own.secret_key, "the secret key");
}

HandshakeWatch::HandshakeWatch(void* context, void* socket, bool curve) : curve_(curve) {
  static std::atomic<std::uint64_t> next{0};
  const std::string endpoint = absl::StrCat("inproc://shepherd.handshake.", next.fetch_add(1));
  if (zmq_socket_monitor(socket, endpoint.c_str(),
                         ZMQ_EVENT_HANDSHAKE_SUCCEEDED | ZMQ_EVENT_HANDSHAKE_FAILED_AUTH |
                             ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL |
                             ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL) != 0) {
    return;  // no explanations then; the socket works the same
  }
  pair_ = zmq_socket(context, ZMQ_PAIR);
  int linger = 0;
  if (pair_ != nullptr) {
    zmq_setsockopt(pair_, ZMQ_LINGER, &linger, sizeof(linger));
    if (zmq_connect(pair_, endpoint.c_str()) != 0) {
      zmq_close(pair_);
      pair_ = nullptr;
    }
  }
}

HandshakeWatch::~HandshakeWatch() {
  if (pair_ != nullptr) zmq_close(pair_);
}

std::string HandshakeWatch::LastFailure() {
  if (pair_ == nullptr) return last_;
  for (;;) {
    zmq_msg_t head;
    zmq_msg_init(&head);
    if (zmq_msg_recv(&head, pair_, ZMQ_DONTWAIT) < 0) {
      zmq_msg_close(&head);
      break;
    }
    std::uint16_t event = 0;
    std::uint32_t value = 0;
    if (zmq_msg_size(&head) == 6) {
      std::memcpy(&event, zmq_msg_data(&head), sizeof(event));
      std::memcpy(&value, static_cast<const char*>(zmq_msg_data(&head)) + 2, sizeof(value));
    }
    const bool more = zmq_msg_more(&head);
    zmq_msg_close(&head);
    while (true) {  // the event's endpoint frame
      if (!more) break;
      zmq_msg_t rest;
      zmq_msg_init(&rest);
      const int got = zmq_msg_recv(&rest, pair_, ZMQ_DONTWAIT);
      const bool again = got >= 0 && zmq_msg_more(&rest);
      zmq_msg_close(&rest);
      if (!again) break;
    }
    switch (event) {
      case ZMQ_EVENT_HANDSHAKE_SUCCEEDED:
        last_.clear();
        break;
      case ZMQ_EVENT_HANDSHAKE_FAILED_AUTH:
        last_ = absl::StrCat("the master refused this peer's CURVE key (ZAP status ", value,
                             "): its .pub file is not in the master's allowed folder");
        break;
      case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL:
        if (value == ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH) {
          last_ = curve_ ? "the master does not use CURVE (no --curve-master-key/--curve-key "
                           "needed)"
                         : "the master uses CURVE: give --curve-master-key (its .pub file) and "
                           "--curve-key (this peer's key pair, allowed by the master)";
        } else if (value == ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC) {
          last_ = "the CURVE handshake failed (is --curve-master-key the master's key?)";
        } else {
          last_ = absl::StrCat("the handshake with the master failed (ZMTP error 0x",
                               absl::Hex(value), ")");
        }
        break;
      case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL:
        // The master hung up first; a more telling failure seen before stays.
        if (last_.empty()) {
          last_ = curve_ ? "the CURVE handshake failed (is --curve-master-key the master's key?)"
                         : "the handshake with the master failed (if it uses CURVE: give "
                           "--curve-master-key and --curve-key)";
        }
        break;
      default:
        break;
    }
  }
  return last_;
}

bool IsLoopbackEndpoint(std::string_view endpoint) {
  absl::string_view ep(endpoint.data(), endpoint.size());
  if (absl::StartsWith(ep, "ipc://") || absl::StartsWith(ep, "inproc://")) return true;
  if (!absl::ConsumePrefix(&ep, "tcp://")) return false;
  // tcp://[source;]host:port: the host is what is bound or reached.
  if (std::size_t semicolon = ep.find(';'); semicolon != absl::string_view::npos) {
    ep.remove_prefix(semicolon + 1);
  }
  std::size_t colon = ep.rfind(':');
  absl::string_view host = colon == absl::string_view::npos ? ep : ep.substr(0, colon);
  if (host == "localhost" || host == "[::1]" || host == "::1") return true;
  if (!absl::ConsumePrefix(&host, "127.")) return false;
  // The rest of a dotted IPv4 address: three numbers.
  int parts = 0;
  for (absl::string_view part : absl::StrSplit(host, '.')) {
    if (part.empty() || part.size() > 3 ||
        part.find_first_not_of("0123456789") != absl::string_view::npos) {
      return false;
    }
    ++parts;
  }
  return parts == 3;
}

}  // namespace shepherd
