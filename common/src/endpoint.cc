#include "shepherd/common/endpoint.h"

#include <string>

namespace shepherd {
namespace {

absl::Status Bad(std::string_view endpoint, std::string_view why) {
  return absl::InvalidArgumentError("'" + std::string(endpoint) + "' is not an endpoint (" +
                                    std::string(why) + ")");
}

bool StartsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

}  // namespace

absl::Status ValidateEndpoint(std::string_view endpoint) {
  constexpr std::string_view kForms = "tcp://HOST:PORT, ipc://PATH or inproc://NAME";
  for (std::string_view prefix : {"ipc://", "inproc://"}) {
    if (StartsWith(endpoint, prefix)) {
      if (endpoint.size() == prefix.size()) return Bad(endpoint, "nothing after " + std::string(prefix));
      return absl::OkStatus();
    }
  }
  if (!StartsWith(endpoint, "tcp://")) return Bad(endpoint, kForms);
  std::string_view address = endpoint.substr(6);
  if (const std::size_t semicolon = address.find(';'); semicolon != std::string_view::npos) {
    address.remove_prefix(semicolon + 1);
  }
  const std::size_t colon = address.rfind(':');
  if (colon == std::string_view::npos) return Bad(endpoint, "tcp:// needs HOST:PORT");
  const std::string_view host = address.substr(0, colon);
  const std::string_view port = address.substr(colon + 1);
  if (host.empty()) return Bad(endpoint, "no host before the port");
  if (host.find_first_of(" \t/") != std::string_view::npos) return Bad(endpoint, "a bad host");
  if (port == "*") return absl::OkStatus();
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string_view::npos ||
      std::stoi(std::string(port)) > 65535) {
    return Bad(endpoint, "the port must be a number from 0 to 65535, or *");
  }
  return absl::OkStatus();
}

}  // namespace shepherd
