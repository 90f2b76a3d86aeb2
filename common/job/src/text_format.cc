#include "shepherd/job/text_format.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>

#include "absl/strings/str_cat.h"
#include "google/protobuf/io/tokenizer.h"
#include "google/protobuf/text_format.h"

namespace shepherd {
namespace {

// Keeps the first error as "LINE:COLUMN: message" (1-based).
class FirstErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  explicit FirstErrorCollector(std::string_view text) : text_(text) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!error_.empty()) return;
    // Protobuf reports an unknown field or enum value at the token after it: point at the
    // name itself (the last occurrence of the quoted name before the reported position).
    std::string name;
    for (const char* marker : {"Unknown enumeration value of \"", "has no field named \""}) {
      std::size_t at = message.find(marker);
      if (at == std::string::npos) continue;
      at += std::strlen(marker);
      name = message.substr(at, message.find('"', at) - at);
    }
    if (!name.empty()) {
      std::size_t offset = 0;
      for (int l = 0; l < line && offset != std::string_view::npos; ++l) {
        offset = text_.find('\n', offset);
        if (offset != std::string_view::npos) ++offset;
      }
      if (offset != std::string_view::npos) {
        std::size_t at = text_.substr(0, offset + column).rfind(name);
        if (at != std::string_view::npos) {
          std::size_t line_start = text_.rfind('\n', at);
          line_start = line_start == std::string_view::npos ? 0 : line_start + 1;
          line = static_cast<int>(std::count(text_.begin(), text_.begin() + at, '\n'));
          column = static_cast<int>(at - line_start);
        }
      }
    }
    error_ = absl::StrCat(line + 1, ":", column + 1, ": ", message);
  }
  void AddWarning(int, google::protobuf::io::ColumnNumber, const std::string&) override {}
  const std::string& error() const { return error_; }

 private:
  std::string_view text_;
  std::string error_;
};


}  // namespace

absl::Status ParseTextFormat(std::string_view text, std::string_view source_name,
                             google::protobuf::Message& out,
                             google::protobuf::TextFormat::ParseInfoTree* locations) {
  google::protobuf::TextFormat::Parser parser;
  FirstErrorCollector errors(text);
  parser.RecordErrorsTo(&errors);
  if (locations != nullptr) parser.WriteLocationsTo(locations);
  if (!parser.ParseFromString(std::string(text), &out)) {
    return absl::InvalidArgumentError(absl::StrCat(std::string(source_name), ":", errors.error()));
  }
  return absl::OkStatus();
}

std::string FieldPosition(const google::protobuf::TextFormat::ParseInfoTree& locations,
                          const google::protobuf::Descriptor& type, std::string_view path) {
  const google::protobuf::TextFormat::ParseInfoTree* tree = &locations;
  const google::protobuf::Descriptor* descriptor = &type;
  std::string found;
  for (std::string_view rest = path; !rest.empty() && tree != nullptr && descriptor != nullptr;) {
    const std::size_t dot = rest.find('.');
    std::string_view segment = rest.substr(0, dot);
    rest = dot == std::string_view::npos ? std::string_view() : rest.substr(dot + 1);
    int index = -1;
    if (const std::size_t open = segment.find('['); open != std::string_view::npos) {
      index = std::atoi(std::string(segment.substr(open + 1)).c_str());
      segment = segment.substr(0, open);
    }
    const google::protobuf::FieldDescriptor* field = descriptor->FindFieldByName(std::string(segment));
    if (field == nullptr || field->is_repeated() != (index >= 0)) break;
    const auto at = tree->GetLocation(field, index);
    if (at.line < 0) break;
    found = absl::StrCat(at.line + 1, ":", at.column + 1);
    if (field->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE) break;
    tree = tree->GetTreeForNested(field, index);
    descriptor = field->message_type();
  }
  return found;
}

}  // namespace shepherd
