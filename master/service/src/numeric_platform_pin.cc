#include "src/numeric_platform_pin.h"

#include "absl/strings/str_cat.h"
#include "spdlog/spdlog.h"
#include "src/fmt_absl.h"

namespace shepherd::service {
namespace {

constexpr const char* kSettingKey = "numeric_platform";

}  // namespace

absl::Status NumericPlatformPin::Restore(std::int64_t unfinished_jobs) {
  auto saved = store_.LoadSetting(kSettingKey);
  if (!saved.ok()) return saved.status();
  if (!saved->has_value()) return absl::OkStatus();
  if (unfinished_jobs > 0) {
    pinned_ = **saved;
    spdlog::info("master: workers must be of numeric platform '{}' (the unfinished jobs' results)",
                 pinned_);
    return absl::OkStatus();
  }
  return store_.SaveSetting(kSettingKey, std::nullopt);
}

std::optional<std::string> NumericPlatformPin::Refusal(const std::string& platform) {
  if (platform.empty()) return std::nullopt;
  if (pinned_.empty()) {
    pinned_ = platform;
    if (absl::Status st = store_.SaveSetting(kSettingKey, pinned_); !st.ok()) {
      spdlog::warn("master: cannot save the numeric platform pin (it holds until the master "
                   "stops): {}", st.message());
    }
    return std::nullopt;
  }
  if (platform == pinned_) return std::nullopt;
  return absl::StrCat("numeric platform '", platform, "' differs from this master's workers' '",
                      pinned_, "': its scores would not be bit-identical (docs/determinism.md)");
}

}  // namespace shepherd::service
